// The firmware component's vertex stage in integers, for cores without an FPU (Cortex-M3, M0+):
// a packed Q16.16 position straight to a snapped window vertex (raster::SnappedVertex) with
// 32 x 32 -> 64-bit multiplies, one 64 / 32-bit division and shifts, the same bits on every
// target. A vertex it cannot place (behind the eye, past near or far, outside the guard band)
// sends its meshlet to the rasterizer's clipping path.
//
// Per frame, each row of window-from-object (window_rows.h) becomes integers with an exponent e
// of its own:
//   D_r = a_r . q + t_r = row_r(p) 2^(e_r + 16)   for q = p in Q16.16
//
//   value   | format            | range and why it fits
//   --------+-------------------+---------------------------------------------------------------
//   q_j     | Q16.16            | |q_j| < 2^30 (kMaxPositionQ16, checked when the pack opens)
//   a_rj    | int32, 2^e_r      | sum_j |a_rj| <= 2^31 - 1 (e_r chosen so)
//   t_r     | int64, 2^(e_r+16) | |t_r| <= 2^61 (e_r chosen so)
//   D_r     | int64             | |a_r . q| < 2^61, so |D_r| < 2^62
//   W_n     | uint32            | D_w shifted to [2^30, 2^31) by k: D_w ~ W_n 2^k
//   R       | uint32            | floor((2^62 - 1) / W_n) in (2^31, 2^32): 1 / D_w ~ R 2^(-62-k),
//           |                   | relative error below 2^-31
//   D_n     | int32             | D_r shifted below 2^30 by j, so |D_n R| < 2^62
//   x, y    | 1/256 pixel       | D_n R 2^(j - 62 - k + e_w - e_r), rounded half up; kept only
//           |                   | within the guard band less a pixel, |x|, |y| < 2^21
//   z       | Q2.30 -> float    | the same with 30 more bits, kept in [0, 2^30]; exact in float
//           |                   | to 24 bits (float of an int32 is correctly rounded)
//   1/w     | float             | float(R) 2^(e_w + 16 - 62 - k), the power of two applied exactly
//
// The snapped x and y are within about 2^-9 pixel of the clipping path's for the same matrix (the
// matrix's rows are kept to 31 bits, better than float's 24), and within about a subpixel of the
// float stage's (float_vertex.h), so the stages draw the same picture but for samples on an edge;
// each is the same bits everywhere.
#pragma once

#include <cstdint>

#include "raster/limits.h"
#include "raster/setup.h"

namespace spectrast::runtime {

struct FixedRow {
  int32_t a[3];
  int64_t t;
  int32_t e;
};

struct FixedWindowTransform {
  FixedRow row[4];  // x, y, z, w
};

// From clip-from-object (row-major, clip = m (p, 1)) for a width x height viewport. Per frame,
// so in double: on a core without an FPU, a few hundred software operations an instance.
FixedWindowTransform fixed_window_transform(const float m[4][4], int32_t width, int32_t height);

namespace detail {

inline int bit_length(uint64_t v) {
  return v == 0 ? 0 : 64 - __builtin_clzll(v);
}

// x 2^e exactly, for results in the normal float range.
inline float scale_by_power_of_two(float x, int e) {
  while (e > 100) x *= 0x1p100f, e -= 100;
  while (e < -100) x *= 0x1p-100f, e += 100;
  const uint32_t bits = uint32_t(e + 127) << 23;
  float p;
  __builtin_memcpy(&p, &bits, sizeof p);
  return x * p;
}

// D / D_w 2^(e_w - e_r + extra), rounded half up, from R and k (the table above); false when its
// magnitude reaches 2^31 - 1.
inline bool ratio(int64_t d, uint32_t r, int k, int shift_base, int32_t* out) {
  if (d == 0) {
    *out = 0;
    return true;
  }
  const uint64_t mag = d < 0 ? 0 - uint64_t(d) : uint64_t(d);
  const int j = bit_length(mag) > 30 ? bit_length(mag) - 30 : 0;
  const int64_t dn = d >> j;  // floor: the same on every target (C++20 defines it)
  const int64_t prod = dn * int64_t{r};
  const int sh = shift_base + k - j;
  if (sh <= 0) return false;  // |D_n R| >= 2^31 when D_n != 0
  if (sh >= 63) {
    *out = 0;
    return true;
  }
  const int64_t v = (prod + (int64_t{1} << (sh - 1))) >> sh;
  if (v >= INT32_MAX || v <= -INT32_MAX) return false;
  *out = int32_t(v);
  return true;
}

}  // namespace detail

// The snapped vertex of packed position q; false when the clipping path has to take it.
inline bool fixed_snap(const FixedWindowTransform& f, const int32_t q[3],
                       raster::SnappedVertex* v) {
  int64_t d[4];
  for (int r = 0; r < 4; ++r) {
    const FixedRow& row = f.row[r];
    d[r] = int64_t{row.a[0]} * q[0] + int64_t{row.a[1]} * q[1] + int64_t{row.a[2]} * q[2] + row.t;
  }
  const int64_t w = d[3];
  if (w <= 0) return false;
  const int bits = detail::bit_length(uint64_t(w));
  const int k = bits - 31;  // W_n = D_w 2^-k in [2^30, 2^31)
  const uint32_t wn = uint32_t(k >= 0 ? uint64_t(w) >> k : uint64_t(w) << -k);
  const uint32_t r = uint32_t(((uint64_t{1} << 62) - 1) / wn);
  const int32_t ew = f.row[3].e;
  constexpr int32_t kLimit = int32_t(raster::kMaxCoordSub) - raster::kSubpixelOne;
  int32_t x, y, z;
  if (!detail::ratio(d[0], r, k, 62 + f.row[0].e - ew, &x) || x < -kLimit || x > kLimit)
    return false;
  if (!detail::ratio(d[1], r, k, 62 + f.row[1].e - ew, &y) || y < -kLimit || y > kLimit)
    return false;
  if (!detail::ratio(d[2], r, k, 62 + f.row[2].e - ew - 30, &z) || z < 0 || z > (1 << 30))
    return false;
  v->x = x;
  v->y = y;
  v->z = float(z) * 0x1p-30f;
  v->inv_w = detail::scale_by_power_of_two(float(r), ew + 16 - 62 - k);
  return true;
}

}  // namespace spectrast::runtime
