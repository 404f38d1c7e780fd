// One frame of the baked scene into an RGB565 framebuffer, with no heap and no OS: the firmware's
// whole job, the same source on a host, an application processor and a Cortex-M.
#pragma once

#include <cstdint>

#include "raster/stats.h"

namespace spectrast::firmware {

struct FrameResult {
  bool ok;        // the arena fitted and the frame is complete
  uint64_t hash;  // FNV-1a of the framebuffer bytes
  raster::FrameStats stats;
};

// fb holds kScene.width * kScene.height pixels.
FrameResult render_frame(uint16_t* fb);

}  // namespace spectrast::firmware
