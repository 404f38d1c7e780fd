// The firmware component's vertex stage in single-precision float, for cores with an FPU
// (Cortex-M4F, M7): a packed Q16.16 position straight to a snapped window vertex
// (raster::SnappedVertex), in IEEE single arithmetic only (+ - * / in a fixed order, no
// contraction), so the same bits on every target with an FPU. A vertex it cannot place (behind
// the eye, past near or far, outside the guard band, not finite) sends its meshlet to the
// rasterizer's clipping path, which works in double.
//
// Per frame, the rows of window_rows.h with the grid's 2^-16 folded into the position columns,
// each rounded once to float.
//
//   value    | range and error
//   ---------+-------------------------------------------------------------------------------
//   q_j      | int16 grid steps, exact in float
//   D_r      | four products and three sums, each rounded: relative error about 2^-22
//   x, y     | D / w in 1/256 pixel, |x|, |y| < 2^21 - 256 (the guard band less a pixel) or the
//            | meshlet clips; float's step there is 2^-3 subpixel, so rounding to the nearest
//            | subpixel (ties to even) by adding and taking away 1.5 2^23 is exact
//   z, 1/w   | float, as the double path gives them to the rasterizer
//
// The snapped x and y are within about a subpixel of the double path's for the same matrix, so the
// stages draw the same picture but for samples within that of an edge.
#pragma once

#include <cstdint>

#include "raster/limits.h"
#include "raster/outcode.h"
#include "raster/setup.h"
#include "runtime/window_rows.h"

namespace spectrast::runtime {

struct FloatWindowTransform {
  float row[4][4];  // x, y, z, w; columns q_0, q_1, q_2, 1
};

// From clip-from-grid (row-major, clip = m (p, 1), p the grid position in its units) for a
// width x height viewport. Per frame, in double, each row rounded once.
inline FloatWindowTransform float_window_transform(const float m[4][4], int32_t width,
                                                   int32_t height) {
  double rows[4][4];
  window_rows(m, width, height, rows);
  FloatWindowTransform f;
  for (int r = 0; r < 4; ++r)
    for (int j = 0; j < 4; ++j)
      f.row[r][j] = float(rows[r][j] * (j < 3 ? 0x1p-16 : 1.0));  // q_j is the position in Q16.16
  return f;
}

namespace detail {

// v rounded to the nearest integer, ties to even, for |v| < 2^22: v + 1.5 2^23 lies in
// (2^23, 2^24), where float's step is 1, so the sum is the rounding and the difference exact.
inline int32_t round_to_int(float v) {
  constexpr float kMagic = 12582912.0f;
  return static_cast<int32_t>((v + kMagic) - kMagic);
}

}  // namespace detail

// The snapped vertex of packed position q; false when the clipping path has to take it.
inline bool float_snap(const FloatWindowTransform& f, const int16_t q[3],
                       raster::SnappedVertex* v) {
  const float p[3] = {float(q[0]), float(q[1]), float(q[2])};
  float d[4];
  for (int r = 0; r < 4; ++r)
    d[r] = ((f.row[r][0] * p[0] + f.row[r][1] * p[1]) + f.row[r][2] * p[2]) + f.row[r][3];
  if (!(d[3] >= float(raster::kMinW))) return false;  // also NaN
  const float inv_w = 1.0f / d[3];
  const float x = d[0] * inv_w, y = d[1] * inv_w, z = d[2] * inv_w;
  constexpr float kLimit = float(raster::kMaxCoordSub - raster::kSubpixelOne);
  if (!(__builtin_fabsf(x) < kLimit && __builtin_fabsf(y) < kLimit && z >= 0 && z <= 1))
    return false;  // also NaN and infinities
  v->x = detail::round_to_int(x);
  v->y = detail::round_to_int(y);
  v->z = z;
  v->inv_w = inv_w;
  return true;
}

}  // namespace spectrast::runtime
