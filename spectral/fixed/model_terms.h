// The terms of Lambert, Phong and Blinn for one light, written once for every fixed-point tier:
//
//   cos_in   = N.L                                   (every model; 0 terms where it is <= 0)
//   specular = (R.V)^n, R = 2 (N.L) N - L             (Phong)
//            = (N.H)^n, H along L + V                 (Blinn)
//
// all Q2.30, N, L and V unit. What differs between the tiers is only their vector arithmetic,
// which an Ops policy supplies: ExactOps (kernels.h: int64 vectors, cos^n from the two vectors by
// pow_q30, the oracle and sampled mode's), FastOps (fast_kernels.h: int32 vectors, two Newton
// steps, the cos^n table) and McuOps (mcu_kernels.h: high-word 32-bit products, one Newton step,
// Blinn's dark-lobe test and its cosine without H's normalisation). An Ops provides:
//
//   Vector, Power                           its vector and its cos^n (an exponent or a table)
//   int32_t dot(a, b)                       a . b of unit vectors, Q2.30, clamped to [-1, 1]
//   Vector reflect(n, l, c)                 2 c N - L for c = N.L
//   Vector half_vector(l, v)                a vector along L + V, exact, not normalised
//   int32_t lobe(power, a, b)               cos(a, b)^n of unit a, b; 0 where a . b <= 0
//   int32_t half_lobe(power, n, h)          cos(N, H)^n of unit N and H = half_vector(l, v);
//                                           0 where N.H <= 0 or H = 0 (L = -V)
#pragma once

#include <cstdint>

#include "spectral/material.h"

namespace spectrast::spectral::fixed {

struct FixedTerms {
  int32_t cos_in;       // Q2.30, > 0 when lit (a dome: its diffuse factor, dome_terms.h)
  int32_t specular;     // Q2.30
  int32_t fresnel_cos;  // Q2.30: the incidence cosine k_s is taken at, N.L (a dome: N.V)
};

template <Model kModel, class Ops>
inline FixedTerms model_terms(const typename Ops::Vector& n, const typename Ops::Vector& l,
                              const typename Ops::Vector& v, const typename Ops::Power& power) {
  const int32_t c = Ops::dot(n, l);
  if (c <= 0) return {0, 0, 0};
  if constexpr (kModel == Model::kLambert) {
    return {c, 0, c};
  } else if constexpr (kModel == Model::kPhong) {
    return {c, Ops::lobe(power, Ops::reflect(n, l, c), v), c};
  } else {
    return {c, Ops::half_lobe(power, n, Ops::half_vector(l, v)), c};
  }
}

}  // namespace spectrast::spectral::fixed
