// spectrast-board: the firmware on a Linux board (or the virtual one under QEMU). Renders the
// scene baked into the image, in fixed point, straight into the board's display (/dev/fbN or a
// mapped region) while driving its frame-start and frame-done lines (libgpiod), waiting on the
// tearing-effect input when the profile has one.
//   spectrast-board BOARD.json [--frames N] [--vcd OUT.vcd] [--check-gpio-errors]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "boards/board_io.h"
#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/render_frame.h"
#include "platform/gpiod_lines.h"
#include "scene/scene_error.h"

namespace {

using namespace spectrast;

struct Args {
  std::string board, vcd;
  int frames = 3;
  bool check_gpio_errors = false;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "spectrast-board: %s\nusage: spectrast-board BOARD.json [--frames N] "
               "[--vcd OUT.vcd] [--check-gpio-errors]\n",
               why);
  return 2;
}

// Asks libgpiod for what cannot be had and prints each refusal: a line already held (by this
// program, as frame_done), a missing chip, an offset past the chip's end, an unknown name.
int check_gpio_errors(const boards::BoardProfile& b, platform::GpioOutput* held) {
  std::string error;
  int refused = 0;
  auto expect_refusal = [&](const char* what, bool opened) {
    std::printf("GPIO-CHECK %s: %s\n", what, opened ? "OPENED (expected an error)" : error.c_str());
    refused += !opened;
    error.clear();
  };
  expect_refusal("busy", platform::open_gpiod_output(b.frame_done, "second_frame_done",
                                                     "spectrast-check", &error) != nullptr);
  expect_refusal("missing-chip", platform::open_gpiod_output({"gpiochip99", 0, ""}, "frame_done",
                                                             "spectrast-check", &error) != nullptr);
  platform::GpioLineRef past = b.frame_done;
  past.offset = 1000;
  past.name.clear();
  expect_refusal("offset", platform::open_gpiod_output(past, "frame_done", "spectrast-check",
                                                       &error) != nullptr);
  expect_refusal("name", platform::open_gpiod_output({"", -1, "NO_SUCH_LINE"}, "frame_done",
                                                     "spectrast-check", &error) != nullptr);
  std::printf("GPIO-CHECK %d of 4 refused (holder %s)\n", refused, held->name().c_str());
  return refused == 4 ? 0 : 1;
}

int run(const Args& a) {
  const boards::BoardProfile board = boards::load_board(a.board);
  const firmware::SceneInfo& s = firmware::kScene;
  if (board.display.width != s.width || board.display.height != s.height) {
    std::fprintf(stderr,
                 "spectrast-board: %s: /display is %dx%d but this image renders %dx%d (set "
                 "SPECTRAST_FIRMWARE_SIZE to the board's size and rebuild)\n",
                 board.path.c_str(), board.display.width, board.display.height, s.width, s.height);
    return 2;
  }
  platform::VcdRecorder vcd;
  boards::BoardDevices dev;
  if (std::string e = boards::open_board_devices(board, vcd, "out/" + board.name + ".fb", &dev);
      !e.empty()) {
    std::fprintf(stderr, "spectrast-board: %s\n", e.c_str());
    return 1;
  }
  const platform::DisplayGeometry& g = dev.display->geometry();
  if (g.width < s.width || g.height < s.height) {
    std::fprintf(stderr, "spectrast-board: the display is %dx%d, smaller than the %dx%d frame\n",
                 g.width, g.height, s.width, s.height);
    return 1;
  }
  std::printf("spectrast-board: %s, display %s\n", board.name.c_str(),
              dev.display->describe().c_str());
  // For a host that checks the screen: the layout as numbers.
  std::printf("FB-LAYOUT %d %d %d %d %d %d %d %d %d\n", g.width, g.height, g.layout.bits_per_pixel,
              g.layout.red.offset, g.layout.red.length, g.layout.green.offset,
              g.layout.green.length, g.layout.blue.offset, g.layout.blue.length);
  int status = 0;
  if (a.check_gpio_errors) status = check_gpio_errors(board, dev.frame_done.get());

  firmware::FrameResult result{};
  const boards::FrameWork work{
      [&] {
        result = firmware::render_frame({dev.display->pixels(), g.stride, g.layout});
      },
      [](platform::Display&) {}};  // the firmware packs as it resolves each tile
  const boards::BoardIo io = dev.io(board.te_timeout_ms);
  for (int i = 0; i < a.frames; ++i) {
    boards::FrameTiming t;
    if (std::string e = boards::run_frame(work, io, &t); !e.empty()) {
      std::fprintf(stderr, "spectrast-board: frame %d: %s\n", i, e.c_str());
      return 1;
    }
    std::printf("FRAME %d %dx%d hash %016llx render %.1f ms total %.1f ms%s%s\n", i, s.width,
                s.height, static_cast<unsigned long long>(result.hash), t.render_ms, t.total_ms,
                result.ok ? "" : " INCOMPLETE", t.te_timed_out ? " te-timeout" : "");
    if (!result.ok) status = 1;
  }
  std::printf("spectrast-board: after %d frames: %s\n", a.frames, dev.display->describe().c_str());
  if (!a.vcd.empty()) {
    if (std::string e = vcd.write(a.vcd); !e.empty()) {
      std::fprintf(stderr, "spectrast-board: %s\n", e.c_str());
      return 1;
    }
  }
  std::fflush(stdout);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--frames" && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 1 || n > 1000000) return usage("--frames takes 1 to 1000000");
      a.frames = int(n);
    } else if (arg == "--vcd" && i + 1 < argc) {
      a.vcd = argv[++i];
    } else if (arg == "--check-gpio-errors") {
      a.check_gpio_errors = true;
    } else if (!arg.empty() && arg[0] != '-' && a.board.empty()) {
      a.board = arg;
    } else {
      return usage(("unexpected argument " + arg).c_str());
    }
  }
  if (a.board.empty()) return usage("a board profile is required");
  try {
    return run(a);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "spectrast-board: %s\n", e.what());
    return 2;
  }
}
