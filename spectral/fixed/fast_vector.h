// Vectors of the fast fixed-point tier (fast_kernels.h): int32 components, every product a
// 32 x 32 -> 64-bit multiply (one instruction on a Cortex-M3 and up), and normalisation by a
// reciprocal square root from a 768-entry table and two Newton steps instead of the exact tier's
// bit-by-bit integer root and 64-bit division (vector.h).
//
//   value                  | format | range and error
//   -----------------------+--------+---------------------------------------------------------
//   input components       | int32  | any common scale, |v_i| <= 2^31 - 1
//   unit vectors, cosines  | Q2.30  | |u_i| <= 1, within 4 steps (3.7e-9) of v / |v| (tested)
//   rsqrt mantissa y       | Q2.30  | 1/sqrt(x) for x = m / 2^32, m in [2^30, 2^32): y in (1, 2)
//
// Newton's step for 1/sqrt(x), y' = y (3 - x y^2) / 2, squares the relative error (times 1.5)
// and always lands below the root: the table's 2^-10 becomes 1.4e-6, then 3e-12, leaving only
// the steps' own rounding (the last step rounds to nearest). One step would leave 1.4e-6 in
// every cosine, which a shininess of 1e6 raises to a factor of e^1.4.
#pragma once

#include <cstdint>

#include "spectral/fixed/q_format.h"
#include "spectral/fixed/vector.h"

namespace spectrast::spectral::fixed {

struct Vec3i {
  int32_t x, y, z;
};

// Start values: 1/sqrt of the midpoint of x in [i / 1024, (i + 1) / 1024), i = 256 .. 1023,
// Q2.30 (3 KiB).
struct RsqrtSeeds {
  uint32_t y[768];
  constexpr RsqrtSeeds() : y() {
    for (uint32_t i = 256; i < 1024; ++i) {
      // y^2 = 2^60 / x_mid = 2^71 / (2i + 1), as 128 * (2^64 / (2i + 1)) to stay in 64 bits.
      y[i - 256] = uint32_t(isqrt64(128 * (~uint64_t{0} / (2 * i + 1))));
    }
  }
};
inline constexpr RsqrtSeeds kRsqrtSeeds{};

// 1 / sqrt(v) = y / 2^e for v >= 1: y in Q2.30 (at most 2^31, for v a power of 4), e in [31, 62].
struct Rsqrt {
  uint32_t y;
  int e;
};
// 1 / sqrt(x) for x = m / 2^32, m in [2^30, 2^32): y in Q2.30.
inline uint32_t rsqrt_mantissa(uint32_t m) {
  uint32_t y = kRsqrtSeeds.y[(m >> 22) - 256];
  for (int step = 0; step < 2; ++step) {
    const uint32_t y2 = uint32_t((uint64_t{y} * y) >> 30);               // Q2.30, below 4
    const uint32_t xy2 = uint32_t((uint64_t{m} * y2) >> 32);             // Q2.30, about 1
    const uint64_t twice = uint64_t{y} * (3u * uint32_t(kOne30) - xy2);  // 2 y' in Q4.60
    y = uint32_t((twice + (step == 1 ? uint64_t{1} << 30 : 0)) >> 31);   // Q2.30
  }
  return y;
}

inline Rsqrt rsqrt(uint64_t v) {
  const int s = __builtin_clzll(v) & ~1;        // even, so the root of 2^s is exact
  const uint32_t m = uint32_t((v << s) >> 32);  // [2^30, 2^32): x = m / 2^32 in [1/4, 1)
  // v = m 2^(32 - s) (the dropped bits are below 2^-30 of it), so 1/sqrt(v) = y 2^(s/2 - 62).
  return {rsqrt_mantissa(m), 62 - s / 2};
}

// v scaled by a power of two so its largest component's magnitude lies in [2^30, 2^31], into
// c; false for the zero vector. Then the square sum is in [2^60, 3 2^62] and a unit vector keeps
// 30 bits however small the input was. The shift is read off the components' one's-complement
// magnitudes, a ^ (a >> 31) (|a|, or |a| - 1 for a < 0: one instruction each, no branch): with
// their top bit at 30 - up, every |c| is at most 2^31 (c = -2^31 fits) and the largest at least
// 2^30. (m | 1: components all in {0, -1} have m = 0 and take up = 30, as 1 and 2 do.)
inline bool scale_to_top(const Vec3i& v, int32_t c[3]) {
  if ((v.x | v.y | v.z) == 0) return false;
  const auto magnitude = [](int32_t a) { return uint32_t(a ^ (a >> 31)); };
  const uint32_t m = magnitude(v.x) | magnitude(v.y) | magnitude(v.z);
  const int up = __builtin_clz(m | 1u) - 1;  // in [0, 30]
  c[0] = int32_t(uint32_t(v.x) << up), c[1] = int32_t(uint32_t(v.y) << up);
  c[2] = int32_t(uint32_t(v.z) << up);
  return true;
}
// The square sum of scale_to_top's components: below 3 2^62, so it fits uint64.
inline uint64_t square_sum(const int32_t c[3]) {
  return uint64_t(int64_t{c[0]} * c[0]) + uint64_t(int64_t{c[1]} * c[1]) +
         uint64_t(int64_t{c[2]} * c[2]);
}

// v / |v| in Q2.30; false for the zero vector (scale_to_top first).
inline bool normalize_fast(Vec3i& v) {
  int32_t c[3];
  if (!scale_to_top(v, c)) return false;
  const uint64_t len2 = square_sum(c);
  // rsqrt(len2) for len2 in [2^60, 2^64), with its two cases' shifts written as constants (a
  // variable 64-bit shift is a dozen instructions on a 32-bit core): the same y and e.
  // u = c 2^30 / |c| = c y 2^(30 - e), rounded, with e - 30 = 32 (len2 >= 2^62) or 31. |c y| <
  // 2^62.
  const auto scaled = [&c](uint32_t y, int shift) {
    const int64_t half = int64_t{1} << (shift - 1);
    return Vec3i{int32_t((int64_t{c[0]} * y + half) >> shift),
                 int32_t((int64_t{c[1]} * y + half) >> shift),
                 int32_t((int64_t{c[2]} * y + half) >> shift)};
  };
  if (len2 >= uint64_t{1} << 62) {
    v = scaled(rsqrt_mantissa(uint32_t(len2 >> 32)), 32);
  } else {
    v = scaled(rsqrt_mantissa(uint32_t(len2 >> 30)), 31);
  }
  return true;
}

// a . b of two Q2.30 vectors, in Q2.30, clamped to [-1, 1].
inline int32_t dot_fast(const Vec3i& a, const Vec3i& b) {
  const int64_t d = (int64_t{a.x} * b.x + int64_t{a.y} * b.y + int64_t{a.z} * b.z) >> 30;
  return clamp_unit_q30(d);
}

// A 64-bit vector whose components fit int32 (the shading inputs' formats guarantee it) as Vec3i;
// a component at +-2^31 (two positions at opposite corners of the range) halves all three.
inline Vec3i narrow(const Vec3& v) {
  const bool fits = v.x >= INT32_MIN && v.x <= INT32_MAX && v.y >= INT32_MIN && v.y <= INT32_MAX &&
                    v.z >= INT32_MIN && v.z <= INT32_MAX;
  return fits ? Vec3i{int32_t(v.x), int32_t(v.y), int32_t(v.z)}
              : Vec3i{int32_t(v.x / 2), int32_t(v.y / 2), int32_t(v.z / 2)};
}

}  // namespace spectrast::spectral::fixed
