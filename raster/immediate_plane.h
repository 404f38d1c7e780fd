// A triangle's depth and perspective-correct weights at its covered pixels, in integers, for the
// immediate walk (immediate_triangle.h): the firmware component's strips. Integer because a core
// without an FPU (Cortex-M3, M0+) spends a software call of 40 to 130 instructions on each float
// operation, and a pixel took about seventeen; here a pixel is multiplies, shifts, one 32-bit
// division and no call, the same bits on every target.
//
// From the unbiased edge values E_k at a covered pixel (0 <= E_k, E_0 + E_1 + E_2 = A, twice the
// area in subpixel^2), brought to 31 bits by one shift t per triangle: E'_k = E_k 2^t with
// A' = A 2^t in [2^30, 2^31).
//
//   value                   | format    | range and error
//   ------------------------+-----------+-------------------------------------------------------
//   z_k (vertex depth)      | Q4.28     | floor(z 2^28) of the snapped float in [0, 1], read off
//                           |           | its bits
//   R = reciprocal(d)       | Q1.31     | 2^63 / d for d in [2^31, 2^32): a 16-bit quotient, one
//                           |           | Newton step; within 2^-28 relative of it, below 2^32
//   K_k = (z_k - z_0) 2^32  | int32     | (z_k - z_0) R(2 A') / 2^30; |K_k| <= 2^30 as |z_k -
//         / A'              |           | z_0| <= 2^28 and 2^32 / A' <= 4
//   depth                   | Q4.28     | z_0 + floor((E'_1 K_1 + E'_2 K_2) / 2^32): |E' K| <
//                           |           | 2^61; within 8 steps (3e-8) of the plane through the
//                           |           | three z_k (tested), 2^-23 of the tile renderer's float
//   iw_k (1 / w_k)          | Q0.24     | relative to the largest 1/w of the three, floored from
//                           |           | its float's mantissa; at least 1 (a vertex 2^24 times
//                           |           | farther than another counts as 2^-24 of it)
//   p_k = E'_k iw_k         | uint64    | below 2^55; their sum S below 2^57
//   s = S / 2^25            | uint32    | at least 2^28 / r, r the ratio of the largest 1/w to
//                           |           | the smallest (S >= A' min iw_k >= 2^53 / r)
//   weight w_k = p_k / S    | Q2.30     | w_1, w_2 from (p_k / 2^25) / s by s's reciprocal, and
//                           |           | w_0 = 1 - w_1 - w_2, so they sum to 1 exactly; within
//                           |           | 2^-26 of the perspective-correct barycentric when
//                           |           | r <= 2 (a micro-triangle's r is within 1.01; tested),
//                           |           | coarser as r grows (2^-15 on the immediate test's
//                           |           | clipped pieces)
//
#pragma once

#include <cstdint>

#include "raster/setup.h"

namespace spectrast::raster {

inline constexpr int kImmediateDepthBits = 28;  // Q4.28 depth: 1 (the far plane) is 2^28
inline constexpr int32_t kImmediateDepthOne = int32_t{1} << kImmediateDepthBits;

namespace detail {

struct FloatParts {
  uint32_t mantissa;  // with its leading 1: [2^23, 2^24), or 0 for zero and subnormals
  int32_t exponent;   // value = mantissa 2^(exponent - 23)
};
inline FloatParts float_parts(float f) {
  uint32_t u;
  __builtin_memcpy(&u, &f, sizeof u);
  const int32_t biased = int32_t(u >> 23 & 0xffu);
  if (biased == 0 || (u >> 31) != 0) return {0, 0};  // zero, subnormal or negative: as 0
  return {(u & 0x7fffffu) | 0x800000u, biased - 127};
}

// floor(z 2^28) of a depth in [0, 1], clamped there: exact, from the float's bits.
inline int32_t depth_q28(float z) {
  const FloatParts p = float_parts(z);
  const int32_t shift = p.exponent + kImmediateDepthBits - 23;
  if (p.mantissa == 0 || shift < -24) return 0;
  if (shift >= 5) return kImmediateDepthOne;  // z >= 2
  const uint32_t q = shift >= 0 ? p.mantissa << shift : p.mantissa >> -shift;
  return q > uint32_t(kImmediateDepthOne) ? kImmediateDepthOne : int32_t(q);
}

// 2^63 / d in Q1.31 for d in [2^31, 2^32): r0 from d's top 16 bits (a 32-bit division, relative
// error below 2^-15), then r1 = r0 (2 - d r0) in Q1.31, where r0 d / 2^32 is d r0 in Q1.31 and
// 2^32 minus it is 2 - d r0 (modulo 2^32: it lies in (0, 2^32)). Error 2^-30 plus the two
// products' floors, 2^-31 each: within 2^-28 relative, below 2^32. (d's top bit is set by the
// callers' ranges; setting it again changes no such d and keeps any other from dividing by 0.)
inline uint32_t reciprocal_q31(uint32_t d) {
  d |= 0x80000000u;
  const uint32_t r0 = (0xffffffffu / (d >> 16)) << 15;
  const uint32_t dr = uint32_t((uint64_t{d} * r0) >> 32);
  return uint32_t((uint64_t{r0} * (0u - dr)) >> 31);
}

inline int leading_zeros64(uint64_t v) {
  return v == 0 ? 64 : __builtin_clzll(v);
}

}  // namespace detail

// The table's per-triangle values, from the snapped vertices and A (> 0).
struct ImmediatePlane {
  using Depth = int32_t;
  using Weight = int32_t;  // Q2.30
  static constexpr int32_t kFar = kImmediateDepthOne;
  struct Edges {
    uint32_t e[3];  // E'
  };
  int32_t z0, k1, k2;
  uint32_t iw[3];
  int32_t shift;  // t: E' = E 2^t, or E / 2^-t floored when t < 0 (A >= 2^31)

  static ImmediatePlane from(const SnappedVertex v[3], int64_t area) {
    ImmediatePlane p;
    p.shift = detail::leading_zeros64(uint64_t(area)) - 33;
    const uint32_t scaled = uint32_t(p.shift >= 0 ? area << p.shift : area >> -p.shift);  // A'
    const uint32_t r = detail::reciprocal_q31(scaled << 1);  // 2^62 / A'
    p.z0 = detail::depth_q28(v[0].z);
    const auto slope = [&](float z) {
      return int32_t((int64_t{detail::depth_q28(z) - p.z0} * int64_t{r}) >> 30);
    };
    p.k1 = slope(v[1].z);
    p.k2 = slope(v[2].z);
    detail::FloatParts w[3];
    int32_t top = INT32_MIN;
    for (int k = 0; k < 3; ++k) {
      w[k] = detail::float_parts(v[k].inv_w);
      if (w[k].mantissa != 0 && w[k].exponent > top) top = w[k].exponent;
    }
    for (int k = 0; k < 3; ++k) {
      const int32_t drop = top - w[k].exponent;
      const uint32_t q = w[k].mantissa == 0 || drop >= 24 ? 0 : w[k].mantissa >> drop;
      p.iw[k] = q == 0 ? 1 : q;
    }
    return p;
  }

  // E' of an unbiased edge value at a covered pixel (0 <= E <= A): below 2^31.
  template <class Int>
  uint32_t scaled(Int e) const {
    return shift >= 0 ? uint32_t(e) << shift : uint32_t(e >> -shift);
  }
  template <class Int>
  Edges edges(const Int unbiased[3]) const {
    return {{scaled(unbiased[0]), scaled(unbiased[1]), scaled(unbiased[2])}};
  }

  int32_t depth(const Edges& v) const {
    const int64_t sum = int64_t{int32_t(v.e[1])} * k1 + int64_t{int32_t(v.e[2])} * k2;
    return z0 + int32_t(sum >> 32);
  }

  void weights(const Edges& v, int32_t w[3]) const {
    const uint32_t* e = v.e;
    uint64_t p[3];
    for (int k = 0; k < 3; ++k) p[k] = uint64_t{e[k]} * iw[k];
    const uint32_t s = uint32_t((p[0] + p[1] + p[2]) >> 25);  // >= 10: some E'_k >= 2^30 / 3
    const int n = __builtin_clz(s | 1u);                      // (s >= 10: the | 1 changes no n)
    const uint32_t r = detail::reciprocal_q31(s << n);
    const auto weight = [&](uint64_t pk) {
      return int32_t((uint64_t{uint32_t(pk >> 25) << n} * r) >> 33);
    };
    w[1] = weight(p[1]);
    w[2] = weight(p[2]);
    w[0] = (int32_t{1} << 30) - w[1] - w[2];
  }
};

}  // namespace spectrast::raster
