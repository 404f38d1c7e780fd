// A dome light's terms (spectral/dome.h) in integers, for every fixed-point tier: the same
// formulas as the float modes' dome_terms, in Q2.30 with int64 products, so the same bits on
// every architecture.
//
//   value                        | format  | range
//   -----------------------------+---------+------------------------------------------------
//   n.u, n.v, r.u (unit vectors) | Q2.30   | [-1, 1], clamped
//   diffuse (1 + n.u) / 2        | Q2.30   | [0, 1]
//   sqrt(m + 1)                  | Q12.20  | isqrt((m + 1) 2^40) from m in Q24.8; <= 1001 for
//                                |         | m <= 10^6 (below 2^30)
//   ramp 0.4 sqrt(m + 1)         | Q12.20  | 2 sqrt / 5 (exact 0.4)
//   share 1/2 + ramp sin         | Q2.30   | (sin ramp) >> 20: below 2^60 before the shift;
//                                |         | clamped to [0, 1]
//   vis                          | Q2.30   | [0, 1]
//   S: 2 / (n + 1), Phong        | Q2.30   | <= 1
//      8 (n.v) / (n + 1), Blinn  | Q2.30   | <= 4, held in int64
//   specular S vis               | Q2.30   | <= 4
//
// A term of 4 does not fit the tiers' Q2.30 factors (Blinn reaches it for n < 7 seen head-on,
// which glTF's roughness 1 maps to), so the terms are returned at a quarter of their value with
// an attenuation of 4 (Q8.24) that each tier's light sum multiplies back (two bits of the
// factors, 4e-9 of 1, go to it).
#pragma once

#include <cstdint>

#include "spectral/fixed/model_terms.h"
#include "spectral/fixed/q_format.h"

namespace spectrast::spectral::fixed {

inline constexpr int32_t kDomeAttenuation = 4 * (int32_t{1} << 24);  // 4 in Q8.24

// A material's constants of its dome terms, worked out once (fixed/prepare.cpp) rather than per
// pixel: the ramp 0.4 sqrt(m + 1) in Q12.20 and Phong's S = 2 / (n + 1) in Q2.30, 2^31 / (n + 1)
// (at most 2^30: n >= 1), from the shininess n in Q24.8 (m = n, or n / 4 for Blinn).
struct DomeLobe {
  int32_t ramp_q20 = 0;
  int32_t solid_q30 = 0;
};

inline DomeLobe dome_lobe(Model model, uint32_t shininess_q8) {
  const uint64_t m_q8 = model == Model::kBlinn ? shininess_q8 / 4 : shininess_q8;
  return {int32_t(int64_t(isqrt64((m_q8 + 256) << 32)) * 2 / 5),
          int32_t((int64_t{1} << 39) / (int64_t{shininess_q8} + 256))};
}

// n and v unit (Q2.30), u the dome's axis (unit, Q2.30), lobe the material's dome_lobe.
// False where the dome adds nothing (the surface faces away from all of it).
template <Model kModel>
inline bool dome_terms_fixed(const int64_t n[3], const int64_t v[3], const int64_t u[3],
                             const DomeLobe& lobe, FixedTerms* t, int32_t* atten) {
  constexpr int64_t kOne = int64_t{1} << 30;
  const auto dot = [](const int64_t* a, const int64_t* b) {
    const int64_t d = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) >> 30;
    return d > kOne ? kOne : (d < -kOne ? -kOne : d);
  };
  const int64_t nu = dot(n, u);
  const int64_t diffuse = (kOne + nu) >> 1;
  const int64_t nv = dot(n, v);
  int64_t specular = 0;
  if constexpr (kModel != Model::kLambert) {
    if (nv > 0) {
      const int64_t r[3] = {((2 * n[0] * nv) >> 30) - v[0], ((2 * n[1] * nv) >> 30) - v[1],
                            ((2 * n[2] * nv) >> 30) - v[2]};
      const int64_t ramp = lobe.ramp_q20;
      const auto share = [ramp](int64_t sine) {
        const int64_t s = (kOne >> 1) + ((sine * ramp) >> 20);
        return s < 0 ? int64_t{0} : (s > kOne ? kOne : s);
      };
      const int64_t to_dome = share(dot(r, u)), above = share(nv);
      const int64_t both = (to_dome * above) >> 30;
      const int64_t nearer = to_dome < above ? to_dome : above;
      const int64_t parallel = nu > 0 ? nu : 0;
      const int64_t vis = both + ((parallel * (nearer - both)) >> 30);
      const int64_t whole = lobe.solid_q30;
      const int64_t solid = kModel == Model::kPhong ? whole : (4 * whole * nv) >> 30;
      specular = (solid * vis) >> 30;
    }
  }
  *t = {int32_t(diffuse >> 2), int32_t(specular >> 2), int32_t(nv > 0 ? nv : 0)};
  *atten = kDomeAttenuation;
  return t->cos_in > 0;
}

}  // namespace spectrast::spectral::fixed
