// One frame of the baked scene into an RGB565 framebuffer, with no heap and no OS: the firmware's
// whole job, the same source on a host, an application processor and a Cortex-M.
#pragma once

#include <cstdint>

#include "platform/pixel_layout.h"
#include "raster/stats.h"

namespace spectrast::firmware {

struct FrameResult {
  bool ok;        // the arena fitted and the frame is complete
  uint64_t hash;  // FNV-1a of the frame's bytes, row by row (no stride padding); 0 if not asked
  raster::FrameStats stats;
};

// The hash is a check, not part of a product's frame: an instruction count can leave it out.
enum class FrameHash : uint8_t { kCompute, kSkip };

// Where the frame goes: kScene.width x kScene.height pixels of `layout`, rows `stride` bytes apart.
struct FrameTarget {
  uint8_t* pixels;
  int32_t stride;
  platform::PixelLayout layout;
};

FrameResult render_frame(const FrameTarget& target, FrameHash hash = FrameHash::kCompute);

// fb holds kScene.width * kScene.height RGB565 pixels.
FrameResult render_frame(uint16_t* fb, FrameHash hash = FrameHash::kCompute);

uint64_t frame_hash(const FrameTarget& target);

}  // namespace spectrast::firmware
