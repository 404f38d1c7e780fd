// Attribute interpolation for the fixed-point path: the rasterizer's perspective-correct
// barycentrics become Q2.30 weights (the one float-to-integer step, a truncation, the same on
// every machine), and positions (Q16.16) and normals (Q2.30) interpolate in integers.
#pragma once

#include <cstdint>

#include "spectral/fixed/fast_vector.h"
#include "spectral/fixed/vector.h"

namespace spectrast::spectral::fixed {

inline void bary_q30(const float bary[3], int32_t out[3]) {
  for (int k = 0; k < 3; ++k) {
    const float w = bary[k] * 1073741824.0f;
    out[k] = w >= 2147483520.0f ? INT32_MAX : (w <= -2147483520.0f ? INT32_MIN : int32_t(w));
  }
}

// int32_t(b * 2^30) for |b| < 2 (a truncation toward zero), from b's bits: b = m 2^(e - 23) with
// the 24-bit significand m (hidden bit set) and e its unbiased exponent, so b 2^30 = m 2^(e + 7):
// m shifted left by e + 7 (at most 7, as |b| < 2: below 2^31) or right by -(e + 7), which drops
// the fraction as the conversion does, then the sign. Subnormals and zero (biased exponent 0)
// are below 2^-126 and give 0, as the multiply does. Tested against the multiply over every
// exponent (tests/spectral/interpolate_test.cpp).
inline int32_t q30_from_float_bits(float b) {
  uint32_t u;
  __builtin_memcpy(&u, &b, sizeof u);
  const int32_t biased = int32_t(u >> 23 & 0xffu);
  const int32_t shift = biased - 127 + 7;  // e + 7
  if (biased == 0 || shift < -24) return 0;
  const uint32_t m = (u & 0x7fffffu) | 0x800000u;
  const uint32_t magnitude = shift >= 0 ? m << shift : m >> -shift;
  return (u >> 31) != 0 ? -int32_t(magnitude) : int32_t(magnitude);
}

// The same for the barycentrics of a sample inside its triangle, as the tile renderer produces
// them: each is a non-negative term over the sum of all three (or a convex combination of clip
// points' barycentrics), so in [0, 1] up to a few ulp, far from the clamps at 2: the same bits
// without their tests.
//
// A core without an FPU (Cortex-M3, M0+) would spend a software multiply and conversion on each
// (about 50 instructions); there the same truncation is read off the float's bits instead
// (q30_from_float_bits), which is exact, so every target keeps the same weights.
inline void bary_q30_inside(const float bary[3], int32_t out[3]) {
#if defined(__arm__) && !defined(__ARM_FP)
  for (int k = 0; k < 3; ++k) out[k] = q30_from_float_bits(bary[k]);
#else
  for (int k = 0; k < 3; ++k) out[k] = int32_t(bary[k] * 1073741824.0f);
#endif
}

// sum_k w_k v_k with Q2.30 weights; |v| < 2^32 per component keeps each product below 2^63.
inline Vec3 interpolate(const int32_t w[3], const Vec3& a, const Vec3& b, const Vec3& c) {
  return {(w[0] * a.x + w[1] * b.x + w[2] * c.x) / kOne30,
          (w[0] * a.y + w[1] * b.y + w[2] * c.y) / kOne30,
          (w[0] * a.z + w[1] * b.z + w[2] * c.z) / kOne30};
}

// The fast tier's interpolation (fast_kernels.h): components read as int32, which the formats
// guarantee (positions within +-16384 units are below 2^30 in Q16.16, normals below 2^30 in
// Q2.30), so each product is one 32 x 32 -> 64-bit multiply-accumulate and their sum stays below
// 3 * 2^61; the sum is floored (an arithmetic shift) rather than truncated.
inline Vec3 interpolate_fast(const int32_t w[3], const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto mix = [w](int64_t p, int64_t q, int64_t r) {
    return (int64_t{w[0]} * int32_t(p) + int64_t{w[1]} * int32_t(q) + int64_t{w[2]} * int32_t(r)) >>
           30;
  };
  return {mix(a.x, b.x, c.x), mix(a.y, b.y, c.y), mix(a.z, b.z, c.z)};
}
// The same from attributes stored as int32 (the firmware's tables): the same bits.
inline Vec3 interpolate_fast(const int32_t w[3], const Vec3i& a, const Vec3i& b, const Vec3i& c) {
  return interpolate_fast(w, Vec3{a.x, a.y, a.z}, Vec3{b.x, b.y, b.z}, Vec3{c.x, c.y, c.z});
}

}  // namespace spectrast::spectral::fixed
