// Board profiles (JSON in boards/): the display's size, pixel format and stride, the GPIO lines
// and their roles, and the target frame rate.
#pragma once

#include <optional>
#include <string>

#include "platform/display.h"

namespace spectrast::boards {

// A GPIO line by chip and offset, or by its line name.
struct LineRef {
  std::string chip;  // "sim" for the simulator, "gpiochip0" on Linux boards
  int offset = -1;
  std::string name;  // a line name (instead of an offset)
  std::string describe() const;
};

struct BoardProfile {
  std::string path, name;
  std::string display_device;  // "" for the simulator's file, "/dev/fb0" on fbdev boards
  platform::DisplayGeometry display;
  LineRef frame_start, frame_done;
  std::optional<LineRef> tearing_effect;
  int te_period_us = 16667;  // simulated tearing-effect rate
  int te_timeout_ms = 100;
  double fps = 30;
};

// Throws scene::SceneError naming the file and JSON path.
BoardProfile load_board(const std::string& path);

}  // namespace spectrast::boards
