// Window from clip space for a width x height viewport, as four rows in double, where both
// vertex stages start (fixed_vertex.h, float_vertex.h):
//   row x: (W/2 * 256) (clip_x + clip_w)   so  row x / row w = x in 1/256 pixel
//   row y: (H/2 * 256) (clip_w - clip_y)   so  row y / row w = y in 1/256 pixel (y down)
//   row z: clip_z, row w: clip_w           so  row z / row w = window depth in [0, 1]
#pragma once

#include <cstdint>

#include "raster/limits.h"

namespace spectrast::runtime {

// m: clip-from-object, row-major (clip = m (p, 1)).
inline void window_rows(const float m[4][4], int32_t width, int32_t height, double rows[4][4]) {
  const double sx = double(width) * 0.5 * raster::kSubpixelOne;
  const double sy = double(height) * 0.5 * raster::kSubpixelOne;
  for (int j = 0; j < 4; ++j) {
    rows[0][j] = sx * (double(m[0][j]) + double(m[3][j]));
    rows[1][j] = sy * (double(m[3][j]) - double(m[1][j]));
    rows[2][j] = double(m[2][j]);
    rows[3][j] = double(m[3][j]);
  }
}

}  // namespace spectrast::runtime
