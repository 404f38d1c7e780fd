// The firmware image's entry on a host (or under qemu-user): render the baked frame, print its
// hash. Bare-metal boards print the same line over semihosting.
#include <cstdio>

#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/render_frame.h"

namespace {
uint16_t g_framebuffer[8 * 1024 * 1024 / 2];  // up to 4 Mpixel
}

int main() {
  using namespace spectrast::firmware;
  if (size_t(kScene.width) * kScene.height > sizeof g_framebuffer / 2) {
    std::printf("firmware: frame too large\n");
    return 1;
  }
  const FrameResult r = render_frame(g_framebuffer);
  std::printf("frame %dx%d hash %016llx triangles %u drawn %u%s\n", kScene.width, kScene.height,
              static_cast<unsigned long long>(r.hash), r.stats.submitted, r.stats.drawn,
              r.ok ? "" : " INCOMPLETE");
  return r.ok ? 0 : 1;
}
