// Vectors in fixed point: normalisation to Q2.30 by an exact integer square root, dot products,
// and 1 - cos of two unit vectors as |a - b|^2 / 2 in Q0.62 (no cancellation near cos = 1).
#pragma once

#include <cstdint>

#include "spectral/fixed/q_format.h"

namespace spectrast::spectral::fixed {

struct Vec3 {
  int64_t x, y, z;  // any common scale on input; Q2.30 once normalised
};

inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

inline uint64_t abs_u(int64_t v) {
  return v < 0 ? 0 - uint64_t(v) : uint64_t(v);
}

// v / |v| in Q2.30, rounded to nearest; false for the zero vector. Components may use any scale
// up to |v_i| < 2^62: they are first shifted so the largest lies in [2^30, 2^31), which keeps the
// sum of squares below 3 * 2^62 (unsigned) and every quotient's numerator below 2^61.
inline bool normalize(Vec3& v) {
  uint64_t m = abs_u(v.x);
  m = abs_u(v.y) > m ? abs_u(v.y) : m;
  m = abs_u(v.z) > m ? abs_u(v.z) : m;
  if (m == 0) return false;
  const int shift = bit_length(m) - 31;
  int64_t c[3] = {v.x, v.y, v.z};
  for (int64_t& e : c) {
    // Shifting a negative value: multiply or divide by a power of two, both defined.
    e = shift > 0 ? e / (int64_t{1} << shift) : e * (int64_t{1} << -shift);
  }
  const uint64_t len2 = uint64_t(c[0] * c[0]) + uint64_t(c[1] * c[1]) + uint64_t(c[2] * c[2]);
  uint64_t root = isqrt64(len2);
  if (len2 - root * root > root) ++root;  // round to nearest: (root + 1/2)^2 = root^2 + root + 1/4
  if (root == 0) return false;
  // Each component: (num + len / 2) / len rounded half away from zero, num = e * 2^30; by one
  // reciprocal for the three quotients (q_format.h, exact).
  const uint64_t recip = reciprocal_of(root);
  for (int64_t& e : c) {
    const uint64_t num = abs_u(e) << 30;  // |e| < 2^31
    const int64_t q = int64_t(div_by_reciprocal(num + root / 2, root, recip));
    e = e < 0 ? -q : q;
  }
  v = {c[0], c[1], c[2]};
  return true;
}

// Dot product of two Q2.30 vectors, in Q2.30, clamped to [-1, 1].
inline int32_t dot30(Vec3 a, Vec3 b) {
  const int64_t d = (a.x * b.x + a.y * b.y + a.z * b.z) / kOne30;
  return clamp_unit_q30(d);
}

// 1 - a.b for unit Q2.30 vectors, in Q0.62, clamped to [0, 1].
inline uint64_t one_minus_cos_q62(Vec3 a, Vec3 b) {
  const Vec3 d = a - b;  // each |component| <= 2^31
  const uint64_t sum = uint64_t(d.x * d.x) + uint64_t(d.y * d.y) + uint64_t(d.z * d.z);  // Q60
  // |a - b|^2 / 2 in Q62 is the Q60 sum times 2; past 1 the angle is beyond 90 degrees.
  return sum >= (kOne62 >> 1) ? kOne62 : sum << 1;
}

}  // namespace spectrast::spectral::fixed
