// The firmware frame loop, one frame at a time: raise frame start, render, pack into the display
// buffer, lower frame start, wait for the tearing-effect edge (with a timeout), present, pulse
// frame done. The desktop simulator (host renderer) and the boards (the baked firmware frame) run
// this same code against their own Display and GPIO implementations.
#pragma once

#include <functional>
#include <string>

#include "platform/display.h"
#include "platform/gpio.h"

namespace spectrast::boards {

struct BoardIo {
  platform::Display* display;
  platform::GpioOutput* frame_start;
  platform::GpioOutput* frame_done;
  platform::GpioInput* tearing_effect;  // optional
  int te_timeout_ms = 100;
};

// What a frame does between the edges: render it, then pack it into the display's buffer.
struct FrameWork {
  std::function<void()> render;
  std::function<void(platform::Display&)> pack;
};

struct FrameTiming {
  double render_ms = 0, pack_ms = 0, wait_ms = 0, present_ms = 0, total_ms = 0;
  bool te_timed_out = false;
};

// Runs one frame; "" or an error (a line that cannot be driven, a display that failed).
std::string run_frame(const FrameWork& work, const BoardIo& io, FrameTiming* timing);

}  // namespace spectrast::boards
