// GPIO lines as the firmware loop sees them: outputs it drives (frame start, frame done) and an
// optional input it waits on (a panel's tearing-effect or vsync line), always with a timeout.
// The simulator's lines record into a Value Change Dump (vcd.h); boards use libgpiod.
#pragma once

#include <chrono>
#include <string>

namespace spectrast::platform {

class GpioOutput {
 public:
  virtual ~GpioOutput() = default;
  virtual std::string set(bool high) = 0;  // "" or an error naming the line
  virtual const std::string& name() const = 0;
};

enum class WaitResult { kEdge, kTimeout, kError };

class GpioInput {
 public:
  virtual ~GpioInput() = default;
  // Waits for the next rising edge, at most `timeout`.
  virtual WaitResult wait_rising(std::chrono::milliseconds timeout, std::string* error) = 0;
  virtual const std::string& name() const = 0;
};

}  // namespace spectrast::platform
