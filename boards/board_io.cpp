#include "boards/board_io.h"

#include <sys/stat.h>

#include "platform/fbdev_display.h"
#include "platform/gpiod_lines.h"

namespace spectrast::boards {
namespace {

constexpr const char* kConsumer = "spectrast";

std::string open_output(const LineRef& line, const std::string& role, platform::VcdRecorder& vcd,
                        std::unique_ptr<platform::GpioOutput>* out) {
  if (line.chip == "sim") {
    *out = platform::make_sim_output(vcd, role);
    return {};
  }
  std::string error;
  *out = platform::open_gpiod_output(line, role, kConsumer, &error);
  return error;
}

}  // namespace

std::string open_board_display(const BoardProfile& b, const std::string& mapped_path,
                               std::unique_ptr<platform::Display>* out) {
  std::string error;
  if (b.display_kind == DisplayKind::kFbdev) {
    auto device = platform::open_fb_device(b.display_device, &error);
    if (!device) return error;
    platform::FbdevOptions o;
    o.double_buffer = b.double_buffer;
    o.vsync_timeout = std::chrono::milliseconds(b.vsync_timeout_ms);
    *out = platform::open_fbdev_display(device, o, &error);
  } else {
    const std::string path = b.display_device.empty() ? mapped_path : b.display_device;
    struct stat st {};
    const bool create = stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode);
    *out = platform::open_mapped_display(path, b.display, create, &error);
  }
  return *out ? std::string() : error;
}

std::string open_board_lines(const BoardProfile& b, platform::VcdRecorder& vcd, BoardDevices* out) {
  if (std::string e = open_output(b.frame_start, "frame_start", vcd, &out->frame_start);
      !e.empty()) {
    return e;
  }
  if (std::string e = open_output(b.frame_done, "frame_done", vcd, &out->frame_done); !e.empty())
    return e;
  if (!b.tearing_effect) return {};
  if (b.tearing_effect->chip == "sim") {
    out->tearing_effect = platform::make_sim_tearing_effect(
        vcd, "tearing_effect", std::chrono::microseconds(b.te_period_us));
    return {};
  }
  std::string error;
  out->tearing_effect = platform::open_gpiod_rising_edge_input(*b.tearing_effect, "tearing_effect",
                                                               kConsumer, &error);
  return error;
}

std::string open_board_devices(const BoardProfile& b, platform::VcdRecorder& vcd,
                               const std::string& mapped_path, BoardDevices* out) {
  if (std::string e = open_board_display(b, mapped_path, &out->display); !e.empty()) return e;
  return open_board_lines(b, vcd, out);
}

}  // namespace spectrast::boards
