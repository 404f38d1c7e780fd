// Sample positions inside a pixel, as offsets from its centre in subpixels (1/256 pixel).
// 4x is the standard pattern of Direct3D 10.1 and Vulkan (standardSampleLocations): in 1/16
// pixel, (-2,-6), (6,-2), (-6,2), (2,6); a rotated grid, so near-horizontal and near-vertical
// edges get four distinct coverage levels.
#pragma once

#include <cstdint>

#include "raster/limits.h"

namespace spectrast::raster {

struct SampleOffset {
  int32_t dx, dy;
};

inline constexpr SampleOffset kSamples1[1] = {{0, 0}};
inline constexpr SampleOffset kSamples4[4] = {{-32, -96}, {96, -32}, {-96, 32}, {32, 96}};

inline const SampleOffset* sample_offsets(int32_t samples) {
  return samples == 4 ? kSamples4 : kSamples1;
}

inline int32_t sample_reach(int32_t samples) {
  return samples == 4 ? kMaxSampleOffsetSub : 0;
}

static_assert(kSamples4[0].dx == -2 * kSubpixelOne / 16 &&
                  kSamples4[0].dy == -6 * kSubpixelOne / 16,
              "offsets are the 1/16-pixel pattern scaled to subpixels");

}  // namespace spectrast::raster
