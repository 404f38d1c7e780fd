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

// cos^n given 1 - cos, in double (the reference's).
inline double pow_from_one_minus(double one_minus, double n) {
  if (one_minus <= 0) return 1.0;
  if (one_minus >= 1) return 0.0;
  return __builtin_exp(n * __builtin_log1p(-one_minus));
}

// ln(1 - x) for x in (0, 1) in float. Below 1/2 by ln(1 - x) = -2 atanh(u), u = x / (2 - x) <= 1/3:
// the odd series to u^15 leaves a relative truncation below (1/9)^8 / 17 < 2e-9. From 1/2 on,
// 1 - x is exact in float (Sterbenz) and logf has no cancellation to suffer.
inline float log_one_minus(float x) {
  if (x >= 0.5f) return __builtin_logf(1.0f - x);
  const float u = x / (2.0f - x), u2 = u * u;
  const float series =
      1.0f +
      u2 * (1.0f / 3 +
            u2 * (1.0f / 5 +
                  u2 * (1.0f / 7 +
                        u2 * (1.0f / 9 + u2 * (1.0f / 11 + u2 * (1.0f / 13 + u2 * (1.0f / 15)))))));
  return -2.0f * u * series;
}

// The float kernels' cos^n: the exponent n ln(1 - (1 - cos)) keeps float's relative error
// (2^-24) on a magnitude below 104 wherever the result is a normal float, so the result is
// within ~2e-5 relative of the double one (stability_test.cpp), at a fraction of the cost.
// Exactly 1 at cos = 1, exactly 0 from cos = 0 and once expf underflows.
inline float pow_from_one_minus(float one_minus, float n) {
  if (one_minus <= 0) return 1.0f;
  if (one_minus >= 1) return 0.0f;
  return __builtin_expf(n * log_one_minus(one_minus));
}

// cos^n in the precision of the kernel: double for the reference, float for float kernels.
template <class T>
inline double pow_cos(T one_minus, double n) {
  if constexpr (sizeof(T) == sizeof(float)) {
    return double(pow_from_one_minus(one_minus, float(n)));
  } else {
    return pow_from_one_minus(double(one_minus), n);
  }
}

struct LightTerms {
  double cos_in;       // N.L, > 0 when lit (a dome: its diffuse factor, dome.h)
  double specular;     // cos^n(psi) (Phong) or (N.H)^n (Blinn); 0 for Lambert
  double fresnel_cos;  // the incidence cosine k_s is taken at: N.L (a dome: N.V)
};

// n: unit normal; l: unit vector to the light; v: unit vector to the viewer.
template <Model kModel, class T>
inline LightTerms light_terms(V3<T> n, V3<T> l, V3<T> v, double shininess) {
  const T cos_in = dot(n, l);
  if (!(cos_in > T(0))) return {0, 0, 0};
  if constexpr (kModel == Model::kLambert) {
    return {double(cos_in), 0, double(cos_in)};
  } else if constexpr (kModel == Model::kPhong) {
    // R = 2 (N.L) N - L is a unit vector when N and L are.
    const V3<T> r = scale(n, T(2) * cos_in) - l;
    const T rv = dot(r, v);
    if (!(rv > T(0))) return {double(cos_in), 0, double(cos_in)};
    return {double(cos_in), pow_cos(one_minus_cos(r, v), shininess), double(cos_in)};
  } else {
    V3<T> h = l + v;
    if (!normalize(h)) return {double(cos_in), 0, double(cos_in)};  // L = -V: no half vector
    const T nh = dot(n, h);
    if (!(nh > T(0))) return {double(cos_in), 0, double(cos_in)};
    return {double(cos_in), pow_cos(one_minus_cos(n, h), shininess), double(cos_in)};
  }
}

}  // namespace spectrast::spectral
