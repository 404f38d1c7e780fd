#include "boards/firmware_loop.h"

#include <chrono>

namespace spectrast::boards {
namespace {

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::string run_frame(const FrameWork& work, const BoardIo& io, FrameTiming* t) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (std::string e = io.frame_start->set(true); !e.empty()) return e;
  work.render();
  const auto rendered = Clock::now();
  work.pack(*io.display);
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
