// Vectors of the microcontroller tier (mcu_kernels.h): every product is the high word of one
// 32 x 32-bit multiply (SMMUL or UMULL on a Cortex-M, a register read, no 64-bit shift or add),
// and a unit vector takes one Newton step from an interpolated start value instead of the fast
// tier's two from a table (fast_vector.h).
//
//   value              | format | range and error
//   -------------------+--------+-------------------------------------------------------------
//   input components   | int32  | any common scale, |v_i| <= 2^31 - 1
//   x (rsqrt argument) | Q0.32  | s / 2^32 in [1/4, 1)
//   start value        | Q2.30  | secant of 1/sqrt(x) between nodes 1/256 apart: above it by at
//                      |        | most h^2/8 max|f''| / f = 2.3e-5 of it (h = 1/256, at x = 1/4)
//   rsqrt y            | Q2.30  | after one Newton step 1.5 (2.3e-5)^2 = 8e-10, plus the steps'
//                      |        | truncations: within 4e-9 of 1/sqrt(x) (tested; 2.6e-9 seen)
//   unit vectors       | Q2.30  | within 6 steps (5.6e-9) of v / |v| (tested; 4.4 seen)
//   cosines (dot_mcu)  | Q2.30  | the high word (Q4.28) times 4: within 8 steps of the product
//                      |        | (tested; 4 seen)
//
// What it costs in the image: a cosine off by d moves cos^n by n d relative. A cosine here is off
// by at most about 2e-8 (two unit vectors' errors and its own), so up to n = 1024 that stays below
// the cos^n table's own 3.3e-5 (power_table.h); sharper materials take the fast tier's kernel
// (kMcuMaxShininessQ8, mcu_kernels.h).
#pragma once

#include <cstdint>

#include "spectral/fixed/fast_vector.h"
#include "spectral/fixed/q_format.h"

namespace spectrast::spectral::fixed {

// (a b) / 2^32, floored: the high word of the 64-bit product.
inline uint32_t mul_hi_u(uint32_t a, uint32_t b) {
  return uint32_t((uint64_t{a} * b) >> 32);
}
inline int32_t mul_hi(int32_t a, int32_t b) {
  return int32_t((int64_t{a} * b) >> 32);
}

// 1/sqrt(x) at the nodes x = i / 256, i = 64 .. 256, Q2.30 (772 bytes).
struct McuRsqrtNodes {
  uint32_t y[193];
  constexpr McuRsqrtNodes() : y() {
    for (uint32_t i = 0; i < 193; ++i) {
      // 2^30 / sqrt((64 + i) / 256) = 4 sqrt(2^64 / (64 + i)), to within 4 steps.
      y[i] = uint32_t(4 * isqrt64(~uint64_t{0} / (64 + i)));
    }
  }
};
inline constexpr McuRsqrtNodes kMcuRsqrtNodes{};

// 1/sqrt(x) for x = s / 2^32, s in [2^30, 2^32): y in Q2.30, in (1, 2].
inline uint32_t rsqrt_mcu(uint32_t s) {
  const uint32_t i = (s >> 24) - 64;  // the node at or below x
  const uint32_t y0 = kMcuRsqrtNodes.y[i], y1 = kMcuRsqrtNodes.y[i + 1];
  uint32_t y = y0 - mul_hi_u(y0 - y1, s << 8);  // s << 8: x's place between the nodes, Q0.32
  // Newton, y' = y (3 - x y^2) / 2: x y <= 1 in Q2.30; x y^2 ~ 1 from its Q4.28 high word.
  const uint32_t xy = mul_hi_u(s, y);
  const uint32_t xyy = mul_hi_u(xy, y) << 2;
  return mul_hi_u(y, 3u * uint32_t(kOne30) - xyy) << 1;
}

// v / |v| in Q2.30; false for the zero vector (scale_to_top first, as normalize_fast).
inline bool normalize_mcu(Vec3i& v) {
  int32_t c[3];
  if (!scale_to_top(v, c)) return false;
  const uint64_t len2 = square_sum(c);
  // x = len2 / 2^64 (len2 >= 2^62) or len2 / 2^62, in [1/4, 1); then |c| = 2^32 sqrt(x) or
  // 2^31 sqrt(x), and c / |c| in Q2.30 is c y / 2^32, or twice that.
  const uint32_t hi = uint32_t(len2 >> 32);
  const bool low = hi < (1u << 30);
  const uint32_t s = low ? (hi << 2 | uint32_t(len2) >> 30) : hi;
  // y = 2^31 (x = 1/4) does not fit a signed factor: as int32 it is INT32_MIN, and y ^ (y >> 31)
  // makes it INT32_MAX, leaving every other y as it is. (Written so, rather than as a clamp, the
  // compiler cannot tell y is non-negative and multiplies signed by signed: one SMULL, not an
  // unsigned multiply and a sign correction.)
  int32_t y = int32_t(rsqrt_mcu(s));
  y ^= y >> 31;
  const int shift = low ? 1 : 0;
  v = {int32_t(uint32_t(mul_hi(c[0], y)) << shift), int32_t(uint32_t(mul_hi(c[1], y)) << shift),
       int32_t(uint32_t(mul_hi(c[2], y)) << shift)};
  return true;
}

// a . b of two Q2.30 vectors (|a|, |b| <= 1 and a bit), in Q2.30, clamped to [-1, 1].
inline int32_t dot_mcu(const Vec3i& a, const Vec3i& b) {
  const int64_t d = int64_t{a.x} * b.x + int64_t{a.y} * b.y + int64_t{a.z} * b.z;
  int32_t h = int32_t(d >> 32);  // Q4.28
  h = h > (1 << 28) ? (1 << 28) : (h < -(1 << 28) ? -(1 << 28) : h);
  return int32_t(uint32_t(h) << 2);
}

}  // namespace spectrast::spectral::fixed
