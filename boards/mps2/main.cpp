// The MPS2 firmware image: renders the baked scene once into a RAM framebuffer with the
// fixed-point path, prints the same frame line as the host's image (firmware_host), then what the
// frame cost in instructions (meaningful under QEMU's -icount shift=0, see cycle_timer.h): the
// frame alone, its hash computed after the count.
#include <cstdio>

#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/render_frame.h"
#include "boards/mps2/cycle_timer.h"

namespace {
uint16_t g_framebuffer[320 * 240];  // RGB565, the largest frame this image takes
}

int main() {
  using namespace spectrast;
  const firmware::SceneInfo& s = firmware::kScene;
  if (s.width * s.height > int32_t(sizeof g_framebuffer / 2)) {
    std::printf("firmware: frame %dx%d is larger than the framebuffer\n", int(s.width),
                int(s.height));
    return 1;
  }
  mps2::CycleTimer timer;
  timer.start();
  constexpr uint32_t kLoop = 1000000;  // 2,000,000 instructions
  const uint32_t loop_ticks = timer.ticks_for_loop(kLoop);
  const uint32_t before = timer.ticks();
  firmware::FrameResult r = firmware::render_frame(g_framebuffer, firmware::FrameHash::kSkip);
  const uint32_t frame_ticks = timer.ticks() - before;
  r.hash = firmware::frame_hash(
      {reinterpret_cast<uint8_t*>(g_framebuffer), s.width * 2, platform::kLayoutRgb565});
  std::printf("frame %dx%d hash %016llx triangles %u drawn %u%s\n", int(s.width), int(s.height),
              static_cast<unsigned long long>(r.hash), unsigned(r.stats.submitted),
              unsigned(r.stats.drawn), r.ok ? "" : " INCOMPLETE");
  // instructions = ticks * (2 * kLoop / loop_ticks), in integers.
  const unsigned long long instructions =
      loop_ticks == 0 ? 0 : (unsigned long long)frame_ticks * (2ull * kLoop) / loop_ticks;
  std::printf(
      "instructions per frame: %llu (%u timer ticks; calibration: %u ticks for %u "
      "instructions)\n",
      instructions, unsigned(frame_ticks), unsigned(loop_ticks), unsigned(2 * kLoop));
  return r.ok ? 0 : 1;
}
