#include "boards/board_profile.h"

#include <fstream>
#include <sstream>

#include "scene/json_reader.h"
#include "scene/scene_error.h"

namespace spectrast::boards {
namespace {

LineRef line(const scene::JsonReader& r, const scene::Json& j, const std::string& p) {
  r.expect_keys(j, p, {"chip", "offset", "name"});
  LineRef l;
  if (j.contains("chip")) l.chip = r.string(j["chip"], scene::child(p, "chip"));
  if (j.contains("offset"))
    l.offset = int(r.integer_in(j["offset"], scene::child(p, "offset"), 0, 1023));
  if (j.contains("name")) l.name = r.string(j["name"], scene::child(p, "name"));
  if (l.offset < 0 && l.name.empty())
    r.fail(p, "a line needs \"offset\" (with \"chip\") or \"name\"");
  return l;
}

// The driver reports an fbdev display's layout and stride; a profile that gave them would be
// ignored, so it may not.
void read_fbdev_display(const scene::JsonReader& r, const scene::Json& d, BoardProfile* b) {
  for (const char* key : {"format", "stride"}) {
    if (d.contains(key))
      r.fail(scene::child("/display", key), "an fbdev display takes this from the driver");
  }
  if (b->display_device.empty()) r.fail("/display", "an fbdev display needs \"device\" (/dev/fb0)");
  if (d.contains("double_buffer"))
    b->double_buffer = r.boolean(d["double_buffer"], "/display/double_buffer");
  if (d.contains("vsync_timeout_ms"))
    b->vsync_timeout_ms =
        int(r.integer_in(d["vsync_timeout_ms"], "/display/vsync_timeout_ms", 1, 10000));
}

void read_mapped_display(const scene::JsonReader& r, const scene::Json& d, BoardProfile* b) {
  for (const char* key : {"double_buffer", "vsync_timeout_ms"}) {
    if (d.contains(key)) r.fail(scene::child("/display", key), "only an fbdev display has this");
  }
  if (!d.contains("format")) r.fail("/display", "expected width, height and format");
  platform::PixelFormat named{};
  platform::parse_pixel_format(
      r.choice(d["format"], "/display/format", {"RGB565", "RGB888", "XRGB8888"}), &named);
  b->display.layout = platform::layout_of(named);
  const int32_t minimum = b->display.width * b->display.layout.bytes_per_pixel();
  b->display.stride = d.contains("stride")
                          ? int32_t(r.integer_in(d["stride"], "/display/stride", minimum, 1 << 20))
                          : minimum;
}

}  // namespace

BoardProfile load_board(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw scene::SceneError(path + ": cannot open board profile");
  std::stringstream text;
  text << in.rdbuf();
  scene::Json j;
  try {
    j = scene::Json::parse(text.str());
  } catch (const scene::Json::exception& e) {
    throw scene::SceneError(path + ": JSON " + e.what());
  }
  const scene::JsonReader r(path);
  r.expect_keys(j, "", {"name", "display", "gpio", "fps"});
  BoardProfile b;
  b.path = path;
  b.name = j.contains("name") ? r.string(j["name"], "/name") : path;
  if (!j.contains("display"))
    r.fail("/display", "expected the display's width, height, format and stride");
  const scene::Json& d = j["display"];
  r.expect_keys(d, "/display",
                {"type", "width", "height", "format", "stride", "device", "double_buffer",
                 "vsync_timeout_ms"});
  if (d.contains("type") && r.choice(d["type"], "/display/type", {"mapped", "fbdev"}) == "fbdev")
    b.display_kind = DisplayKind::kFbdev;
  if (!d.contains("width") || !d.contains("height"))
    r.fail("/display", "expected width and height");
  b.display.width = int32_t(r.integer_in(d["width"], "/display/width", 1, 4096));
  b.display.height = int32_t(r.integer_in(d["height"], "/display/height", 1, 4096));
  if (d.contains("device")) b.display_device = r.string(d["device"], "/display/device");
  if (b.display_kind == DisplayKind::kFbdev)
    read_fbdev_display(r, d, &b);
  else
    read_mapped_display(r, d, &b);
  if (!j.contains("gpio")) r.fail("/gpio", "expected frame_start and frame_done lines");
  const scene::Json& g = j["gpio"];
  r.expect_keys(g, "/gpio",
                {"frame_start", "frame_done", "tearing_effect", "te_period_us", "te_timeout_ms"});
  if (!g.contains("frame_start") || !g.contains("frame_done"))
    r.fail("/gpio", "expected frame_start and frame_done");
  b.frame_start = line(r, g["frame_start"], "/gpio/frame_start");
  b.frame_done = line(r, g["frame_done"], "/gpio/frame_done");
  if (g.contains("tearing_effect"))
    b.tearing_effect = line(r, g["tearing_effect"], "/gpio/tearing_effect");
  auto same = [](const LineRef& a, const LineRef& c) {
    return a.chip == c.chip && a.offset == c.offset && a.name == c.name;
  };
  if (same(b.frame_start, b.frame_done))
    r.fail("/gpio/frame_done", "the same line as frame_start; each role needs its own line");
  if (b.tearing_effect &&
      (same(*b.tearing_effect, b.frame_start) || same(*b.tearing_effect, b.frame_done))) {
    r.fail("/gpio/tearing_effect",
           "an input cannot be a line the profile drives as an output (frame_start, frame_done)");
  }
  if (g.contains("te_period_us")) {
    // 0: the simulated panel never raises it (a line not connected: every wait times out).
    b.te_period_us = int(r.integer_in(g["te_period_us"], "/gpio/te_period_us", 0, 1000000));
    if (b.te_period_us > 0 && b.te_period_us < 100)
      r.fail("/gpio/te_period_us", "0 (never) or 100 to 1000000 microseconds");
  }
  if (g.contains("te_timeout_ms"))
    b.te_timeout_ms = int(r.integer_in(g["te_timeout_ms"], "/gpio/te_timeout_ms", 1, 10000));
  if (j.contains("fps")) b.fps = r.number_in(j["fps"], "/fps", 0.1, 1000);
  return b;
}

}  // namespace spectrast::boards
