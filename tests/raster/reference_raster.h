// An independent scalar rasterizer for tests: every sample of the bounding box tested directly
// against three exact edge functions (128-bit), no tiles, no hierarchy, no incremental stepping.
// Its fill rule is written the textbook way (a top edge is horizontal with the triangle below it;
// a left edge has the triangle to its right), not the way raster/setup.cpp encodes it.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "raster/vertex.h"

namespace spectrast::test {

struct SubpixelPoint {
  int64_t x, y;
};

// Snaps like the rasterizer promises (round to nearest, ties to even), with no range limit.
SubpixelPoint reference_snap(float x, float y);

// Calls hit(x, y, sample) for every covered sample of the triangle inside width x height.
// samples is 1 or 4. Zero-area triangles cover nothing. Both windings are rasterized.
void reference_rasterize(const SubpixelPoint v[3], int32_t width, int32_t height, int32_t samples,
                         const std::function<void(int32_t, int32_t, int)>& hit);

// Distance in subpixels from a sample to the nearest of the triangle's three edge lines.
double distance_to_edges(const SubpixelPoint v[3], int64_t sx, int64_t sy);

}  // namespace spectrast::test
