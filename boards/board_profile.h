// Board profiles (JSON in boards/): the display's size, pixel format and stride, the GPIO lines
// and their roles, and the target frame rate.
#pragma once

#include <optional>
#include <string>

#include "platform/display.h"
#include "platform/gpio_line.h"

namespace spectrast::boards {

// A GPIO line by chip and offset, or by its line name; chip "sim" is the simulator's VCD.
using LineRef = platform::GpioLineRef;

enum class DisplayKind {
  kMapped,  // a file or device region of the profile's geometry and format
  kFbdev,   // /dev/fbN: geometry and layout from the driver; width, height: the frame rendered
};

struct BoardProfile {
  std::string path, name;
  DisplayKind display_kind = DisplayKind::kMapped;
  std::string display_device;  // mapped: "" for the simulator's file; fbdev: "/dev/fb0"
  platform::DisplayGeometry display;
  bool double_buffer = true;   // fbdev: pan between two buffers when the driver allows
  int vsync_timeout_ms = 100;  // fbdev: the longest wait in FBIO_WAITFORVSYNC
  LineRef frame_start, frame_done;
  std::optional<LineRef> tearing_effect;
  int te_period_us = 16667;  // simulated tearing-effect rate
  int te_timeout_ms = 100;
  double fps = 30;
};

// Throws scene::SceneError naming the file and JSON path.
BoardProfile load_board(const std::string& path);

}  // namespace spectrast::boards
