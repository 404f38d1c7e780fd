// How a board profile names a GPIO line: by chip and offset, or by the line's name (the
// device tree's gpio-line-names), optionally on one chip.
#pragma once

#include <string>

namespace spectrast::platform {

struct GpioLineRef {
  std::string chip;  // "sim" for the simulator; "gpiochip0", "/dev/gpiochip0" or a chip label
  int offset = -1;
  std::string name;  // a line name, instead of an offset
  std::string describe() const {
    return name.empty() ? chip + " line " + std::to_string(offset)
                        : "line \"" + name + "\"" + (chip.empty() ? "" : " on " + chip);
  }
};

}  // namespace spectrast::platform
