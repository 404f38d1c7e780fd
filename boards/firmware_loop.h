// The firmware frame loop, one frame at a time: raise frame start, render, pack into the display
// buffer, lower frame start, wait for the tearing-effect edge (with a timeout), present, pulse
// frame done. The desktop simulator and the boards run this same code against their own
// Display and GPIO implementations.
#pragma once

#include <string>

#include "platform/display.h"
#include "platform/gpio.h"
#include "scene/renderer.h"

namespace spectrast::boards {

struct BoardIo {
  platform::Display* display;
  platform::GpioOutput* frame_start;
  platform::GpioOutput* frame_done;
  platform::GpioInput* tearing_effect;  // optional
  int te_timeout_ms = 100;
};

struct FrameTiming {
  double render_ms = 0, pack_ms = 0, wait_ms = 0, present_ms = 0, total_ms = 0;
  bool te_timed_out = false;
};

// Packs a rendered frame's linear RGB into the display buffer (the top-left part when sizes
// differ), in the display's pixel format, honouring its stride.
void pack_frame(const scene::Frame& frame, const platform::DisplayGeometry& g, uint8_t* pixels);

// Runs one frame; "" or an error (a line that cannot be driven, a display that failed).
std::string run_frame(scene::Renderer& renderer, scene::Frame& frame, const BoardIo& io,
                      FrameTiming* timing);

}  // namespace spectrast::boards
