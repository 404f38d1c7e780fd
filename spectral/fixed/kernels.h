// The fixed-point shading kernels: baked and sampled, for MCUs without an FPU. Inputs and
// coefficients are integers prepared before the frame (prepare.h); the frame loop does integer
// arithmetic only, so results are bit-identical on every architecture. Output: linear RGB in the
// display's primaries with exposure applied, Q8.24, saturating.
#pragma once

#include <cstdint>

#include "spectral/bake.h"
#include "spectral/fixed/dome_terms.h"
#include "spectral/fixed/model_terms.h"
#include "spectral/fixed/power.h"
#include "spectral/fixed/vector.h"

namespace spectrast::spectral::fixed {

struct Rgb24 {
  int32_t r, g, b;  // Q8.24
};

struct ShadingInput {
  Vec3 position;  // Q16.16 world units
  Vec3 normal;    // any scale
  Vec3 eye;       // Q16.16
};

struct Light {
  LightType type;
  Vec3 to_light;  // directional: unit, Q2.30; spot: minus its axis, unit, Q2.30
  Vec3 position;  // point and spot: Q16.16
  // Spot: the cone's scale and offset (spectral/spot.h) in Q12.20: scale <= 1000 and
  // |offset| <= 1000 (the 1e-3 floor on cos(inner) - cos(outer)) are within +-2048.
  int32_t spot_scale = 0, spot_offset = 0;
};

// A spot light's cone (spectral/spot.h) in integers, on its point light's attenuation (Q8.24),
// for l the unit vector to the light (Q2.30):
//   c = (l . to_light) >> 30           Q2.30, |c| <= 2^30 and a few steps
//   t = (c scale + offset 2^30) >> 20  Q2.30 (Q2.30 x Q12.20 is Q.50): each term below 2^60;
//                                      clamped to [0, 2^30]
//   t^2 >> 30                          Q2.30 in [0, 2^30]; times atten (< 2^31) below 2^61, and
//                                      >> 30 is Q8.24 again, at most atten
inline int32_t spot_attenuate(const Light& light, int64_t lx, int64_t ly, int64_t lz,
                              int32_t atten) {
  const int64_t c = (lx * light.to_light.x + ly * light.to_light.y + lz * light.to_light.z) >> 30;
  int64_t t = (c * light.spot_scale + (int64_t{light.spot_offset} << 30)) >> 20;
  t = t < 0 ? 0 : (t > kOne30 ? kOne30 : t);
  return int32_t((int64_t{atten} * ((t * t) >> 30)) >> 30);
}

struct Lights {
  uint32_t count = 0;
  Light light[kMaxLights];
};

// Per (material, light): colour coefficients in Q8.24 (display RGB, exposure folded in).
struct BakedPair {
  int32_t kd[3];
  int32_t ks[3];
  int32_t table[kBakedTableSize][3];
};

struct BakedMaterial {
  Model model = Model::kLambert;
  BakedSpecular specular = BakedSpecular::kNone;
  bool has_diffuse = false;
  uint32_t shininess_q8 = 256;
  DomeLobe dome;  // dome_lobe(model, shininess_q8)
  BakedPair pair[kMaxLights];
};

inline constexpr int kFresnelNodes = 33;  // per-sample Fresnel tables of the sampled fixed kernel

struct SampledMaterial {
  Model model = Model::kLambert;
  SpecularKind specular = SpecularKind::kNone;
  bool has_diffuse = false;
  uint32_t shininess_q8 = 256;
  DomeLobe dome;                                // dome_lobe(model, shininess_q8)
  uint32_t count = 0;                           // spectral samples
  int32_t kd[kMaxSamples];                      // Q2.30
  int32_t ks[kMaxSamples];                      // constant k_s, Q2.30
  int32_t fresnel[kMaxSamples][kFresnelNodes];  // Fresnel k_s over cos, Q2.30
};

// Per (light, sample): E_li times the sample's RGB weight, Q8.24.
struct SampledLights {
  uint32_t count = 0;
  uint32_t samples = 0;
  int32_t weight[kMaxLights][kMaxSamples][3];
};

// Unit vector to the light and its attenuation (Q8.24; 1 for directional), or false at the light.
inline bool light_vector(const Light& light, Vec3 p, Vec3* l, int32_t* atten) {
  if (light.type == LightType::kDirectional) {
    *l = light.to_light;
    *atten = kOne24;
    return true;
  }
  Vec3 d = light.position - p;
  // r^2 in Q32.32 needs |d| < 2^31 per component: positions are Q16.16 within +-16384 units.
  const uint64_t r2 = uint64_t(d.x * d.x) + uint64_t(d.y * d.y) + uint64_t(d.z * d.z);
  if (!normalize(d) || r2 == 0) return false;
  const uint64_t a = (uint64_t{1} << 56) / r2;  // 1 / r^2 in Q8.24
  *atten = a > uint64_t(INT32_MAX) ? INT32_MAX : int32_t(a);
  if (light.type == LightType::kSpot) *atten = spot_attenuate(light, d.x, d.y, d.z, *atten);
  *l = d;
  return true;
}

// The exact tier's vector arithmetic for model_terms (model_terms.h): int64 vectors, unit ones in
// Q2.30; cos^n from the two vectors by pow_q30 (power.h), the shininess n in Q24.8.
struct ExactOps {
  using Vector = Vec3;
  using Power = uint32_t;
  static int32_t dot(const Vec3& a, const Vec3& b) { return dot30(a, b); }
  static Vec3 reflect(const Vec3& n, const Vec3& l, int32_t c) {
    return {2 * n.x * c / kOne30 - l.x, 2 * n.y * c / kOne30 - l.y, 2 * n.z * c / kOne30 - l.z};
  }
  static Vec3 half_vector(const Vec3& l, const Vec3& v) { return l + v; }
  static int32_t lobe(uint32_t n_q8, const Vec3& a, const Vec3& b) {
    if (dot30(a, b) <= 0) return 0;
    return int32_t(pow_q30(one_minus_cos_q62(a, b), n_q8));
  }
  static int32_t half_lobe(uint32_t n_q8, const Vec3& n, Vec3 h) {
    return fixed::normalize(h) ? lobe(n_q8, n, h) : 0;
  }
};

// factor (Q2.30) * attenuation (Q8.24) in Q2.30, saturating.
inline int64_t attenuate(int32_t factor, int32_t atten) {
  return atten == kOne24 ? factor : mul_shift_sat(factor, atten, 24);
}

inline Rgb24 finish(const int64_t acc[3]) {
  return {saturate_i32(acc[0]), saturate_i32(acc[1]), saturate_i32(acc[2])};
}

// Where a cosine falls in a table of `nodes` entries over [0, 1]: node j and the Q2.30 fraction.
struct TableStep {
  int64_t j, f;
};
inline TableStep table_step(int32_t cos_in, int nodes) {
  const int64_t u = int64_t{cos_in} * (nodes - 1);
  int64_t j = u >> 30;
  j = j > nodes - 2 ? nodes - 2 : j;
  return {j, u - (j << 30)};
}
inline int32_t lerp_q30(int64_t a, int64_t b, int64_t f) {
  return saturate_i32(a + ((b - a) * f >> 30));
}

// The one light loop of every fixed-point kernel: for each light, its vector to the point and
// its attenuation (Q8.24) from `light_vector(light, &l, &atten)` (false: the point is at the
// light), the model's terms from `terms(l)`, and `lit(light index, terms, atten)` where the
// light lights the point (cos_in > 0). Always inline: GCC 12 otherwise leaves it out of line in
// the exact tier's kernels, their captures passed through memory (docs/performance-log.md).
// With kDomes, a dome light's terms and attenuation come from `dome(light, &terms, &atten)`
// instead (dome_terms.h); without it the loop has no dome test (the fast and microcontroller
// tiers where the light set has no dome: the firmware component's kernels).
struct NoDomes {
  bool operator()(const Light&, FixedTerms*, int32_t*) const { return false; }
};
template <class Vector, bool kDomes = false, class LightVector, class Terms, class Lit,
          class Dome = NoDomes>
[[gnu::always_inline]] inline void for_lit_lights(const Lights& lights,
                                                  const LightVector& light_vector,
                                                  const Terms& terms, const Lit& lit,
                                                  const Dome& dome = {}) {
  for (uint32_t li = 0; li < lights.count; ++li) {
    int32_t atten = kOne24;
    if constexpr (kDomes) {
      if (lights.light[li].type == LightType::kDome) {
        FixedTerms t;
        if (dome(lights.light[li], &t, &atten)) lit(li, t, atten);
        continue;
      }
    }
    Vector l;
    if (!light_vector(lights.light[li], &l, &atten)) continue;
    const FixedTerms t = terms(l);
    if (t.cos_in <= 0) continue;
    lit(li, t, atten);
  }
}

// The exact tier's: N and V normalised, then per_light(light index, terms, diffuse factor,
// specular factor, acc) for every light that lights the point, the factors attenuated.
template <Model kModel, class PerLight>
Rgb24 over_lit_lights(const ShadingInput& in, const Lights& lights, uint32_t shininess_q8,
                      const DomeLobe& dome, PerLight&& per_light) {
  Vec3 n = in.normal, v = in.eye - in.position;
  if (!normalize(n) || !normalize(v)) return {0, 0, 0};
  int64_t acc[3] = {0, 0, 0};
  for_lit_lights<Vec3, true>(
      lights,
      [&](const Light& light, Vec3* l, int32_t* atten) {
        return light_vector(light, in.position, l, atten);
      },
      [&](const Vec3& l) { return model_terms<kModel, ExactOps>(n, l, v, shininess_q8); },
      [&](uint32_t li, const FixedTerms& t, int32_t atten) {
        per_light(li, t, attenuate(t.cos_in, atten), attenuate(t.specular, atten), acc);
      },
      [&](const Light& light, FixedTerms* t, int32_t* atten) {
        const int64_t nn[3] = {n.x, n.y, n.z}, vv[3] = {v.x, v.y, v.z};
        const int64_t u[3] = {light.to_light.x, light.to_light.y, light.to_light.z};
        return dome_terms_fixed<kModel>(nn, vv, u, dome, t, atten);
      });
  return finish(acc);
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
Rgb24 shade_baked(const ShadingInput& in, const BakedMaterial& m, const Lights& lights) {
  return over_lit_lights<kModel>(
      in, lights, m.shininess_q8, m.dome,
      [&](uint32_t li, const FixedTerms& t, int64_t cd, int64_t cs, int64_t* acc) {
        const BakedPair& p = m.pair[li];
        const TableStep step =
            table_step(t.fresnel_cos, kBakedTableSize);  // node j at cos = j / (N - 1)
        for (int c = 0; c < 3; ++c) {
          int64_t sum = 0;
          if constexpr (kDiffuse) sum += mul_shift_sat(cd, p.kd[c], 30);
          if constexpr (kSpec == BakedSpecular::kConstant) {
            sum += mul_shift_sat(cs, p.ks[c], 30);
          } else if constexpr (kSpec == BakedSpecular::kTable) {
            sum +=
                mul_shift_sat(cs, lerp_q30(p.table[step.j][c], p.table[step.j + 1][c], step.f), 30);
          }
          acc[c] = saturate_acc(acc[c] + sum);
        }
      });
}

template <Model kModel, SpecularKind kSpec, bool kDiffuse>
Rgb24 shade_sampled(const ShadingInput& in, const SampledMaterial& m, const SampledLights& w,
                    const Lights& lights) {
  return over_lit_lights<kModel>(
      in, lights, m.shininess_q8, m.dome,
      [&](uint32_t li, const FixedTerms& t, int64_t cd, int64_t cs, int64_t* acc) {
        const TableStep step = table_step(t.fresnel_cos, kFresnelNodes);
        for (uint32_t i = 0; i < m.count; ++i) {
          int64_t r = 0;  // reflected fraction for this sample, Q2.30 scale
          if constexpr (kDiffuse) r += mul_shift_sat(cd, m.kd[i], 30);
          if constexpr (kSpec == SpecularKind::kConstant) {
            r += mul_shift_sat(cs, m.ks[i], 30);
          } else if constexpr (kSpec != SpecularKind::kNone) {
            r += mul_shift_sat(cs, lerp_q30(m.fresnel[i][step.j], m.fresnel[i][step.j + 1], step.f),
                               30);
          }
          for (int c = 0; c < 3; ++c)
            acc[c] = saturate_acc(acc[c] + mul_shift_sat(r, w.weight[li][i][c], 30));
        }
      });
}

}  // namespace spectrast::spectral::fixed
