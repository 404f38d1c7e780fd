// The angular terms of Lambert, Phong and Blinn at one shading point, for one light, computed so
// they stay finite and accurate at the extremes: 1 - cos comes from |a - b|^2 / 2 of two unit
// vectors (no cancellation near cos = 1), and cos^n = exp(n log1p(-(1 - cos))) is monotone in n
// and underflows to exactly zero. A zero-length normal, a light behind the surface (N.L <= 0)
// and L = -V (no half vector) all give zero, never NaN.
#pragma once

#include "spectral/material.h"
#include "spectral/math.h"

namespace spectrast::spectral {

template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
inline T dot(V3<T> a, V3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
inline V3<T> operator-(V3<T> a, V3<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline V3<T> operator+(V3<T> a, V3<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline V3<T> scale(V3<T> a, T s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
inline T sqrt_t(T v) {
  if constexpr (sizeof(T) == sizeof(float)) {
    return __builtin_sqrtf(v);
  } else {
    return __builtin_sqrt(v);
  }
}
// Unit vector, or false for a zero (or non-finite) length.
template <class T>
inline bool normalize(V3<T>& v) {
  const T len2 = dot(v, v);
  if (!(len2 > T(0)) || len2 - len2 != T(0)) return false;
  v = scale(v, T(1) / sqrt_t(len2));
  return true;
}

// 1 - a.b for unit vectors a and b, without cancellation.
template <class T>
inline T one_minus_cos(V3<T> a, V3<T> b) {
  const V3<T> d = a - b;
  const T r = T(0.5) * dot(d, d);
  return r > T(1) ? T(1) : r;  // the half-space beyond is clamped to cos = 0 by the callers
}

// cos^n given 1 - cos, in double for every precision: n up to 1e6 needs it near cos = 1.
inline double pow_from_one_minus(double one_minus, double n) {
  if (one_minus <= 0) return 1.0;
  if (one_minus >= 1) return 0.0;
  return __builtin_exp(n * __builtin_log1p(-one_minus));
}

struct LightTerms {
  double cos_in;    // N.L, > 0 when lit
  double specular;  // cos^n(psi) (Phong) or (N.H)^n (Blinn); 0 for Lambert
};

// n: unit normal; l: unit vector to the light; v: unit vector to the viewer.
template <Model kModel, class T>
inline LightTerms light_terms(V3<T> n, V3<T> l, V3<T> v, double shininess) {
  const T cos_in = dot(n, l);
  if (!(cos_in > T(0))) return {0, 0};
  if constexpr (kModel == Model::kLambert) {
    return {double(cos_in), 0};
  } else if constexpr (kModel == Model::kPhong) {
    // R = 2 (N.L) N - L is a unit vector when N and L are.
    const V3<T> r = scale(n, T(2) * cos_in) - l;
    const T rv = dot(r, v);
    if (!(rv > T(0))) return {double(cos_in), 0};
    return {double(cos_in), pow_from_one_minus(double(one_minus_cos(r, v)), shininess)};
  } else {
    V3<T> h = l + v;
    if (!normalize(h)) return {double(cos_in), 0};  // L = -V: no half vector
    const T nh = dot(n, h);
    if (!(nh > T(0))) return {double(cos_in), 0};
    return {double(cos_in), pow_from_one_minus(double(one_minus_cos(n, h)), shininess)};
  }
}

}  // namespace spectrast::spectral
