#include "boards/firmware_loop.h"

#include <algorithm>
#include <chrono>

namespace spectrast::boards {
namespace {

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

void pack_frame(const scene::Frame& f, const platform::DisplayGeometry& g, uint8_t* pixels) {
  const int bpp = g.layout.bytes_per_pixel();
  const int32_t w = std::min(f.width, g.width), h = std::min(f.height, g.height);
  for (int32_t y = 0; y < h; ++y) {
    uint8_t* row = pixels + size_t(y) * g.stride;
    for (int32_t x = 0; x < w; ++x) {
      platform::pack_pixel(g.layout, x, y, &f.rgb[3 * (size_t(y) * f.width + x)],
                           row + size_t(x) * bpp);
    }
  }
}

std::string run_frame(scene::Renderer& renderer, scene::Frame& frame, const BoardIo& io,
                      FrameTiming* t) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (std::string e = io.frame_start->set(true); !e.empty()) return e;
  renderer.render(frame);
  const auto rendered = Clock::now();
  pack_frame(frame, io.display->geometry(), io.display->pixels());
  const auto packed = Clock::now();
  if (std::string e = io.frame_start->set(false); !e.empty()) return e;
  t->te_timed_out = false;
  if (io.tearing_effect != nullptr) {
    std::string error;
    const platform::WaitResult w =
        io.tearing_effect->wait_rising(std::chrono::milliseconds(io.te_timeout_ms), &error);
    if (w == platform::WaitResult::kError) return error;
    t->te_timed_out =
        w == platform::WaitResult::kTimeout;  // present anyway: a late frame beats none
  }
  const auto waited = Clock::now();
  if (std::string e = io.display->present(); !e.empty()) return e;
  if (std::string e = io.frame_done->set(true); !e.empty()) return e;
  if (std::string e = io.frame_done->set(false); !e.empty()) return e;
  const auto done = Clock::now();
  t->render_ms = ms(start, rendered);
  t->pack_ms = ms(rendered, packed);
  t->wait_ms = ms(packed, waited);
  t->present_ms = ms(waited, done);
  t->total_ms = ms(start, done);
  return {};
}

}  // namespace spectrast::boards
