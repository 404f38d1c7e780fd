// The fast fixed-point tier of the baked kernels, for microcontrollers: the same inputs, tables
// and Q8.24 output as kernels.h, in 32-bit arithmetic (32 x 32 -> 64-bit products): unit
// vectors from a table-seeded reciprocal square root (fast_vector.h) and cos^n from a
// per-material table (power_table.h) instead of the exact tier's integer root and power series.
// Integer arithmetic only, so it too gives the same bits on every architecture; what it costs in
// accuracy is measured against the reference in docs/accuracy.md.
#pragma once

#include <cstdint>

#include "spectral/fixed/fast_vector.h"
#include "spectral/fixed/kernels.h"
#include "spectral/fixed/power_table.h"

namespace spectrast::spectral::fixed {

// Unit vector to the light (Q2.30) and its attenuation (Q8.24, 1 for directional); false at the
// light itself.
inline bool light_vector_fast(const Light& light, const Vec3& p, Vec3i* l, int32_t* atten) {
  if (light.type == LightType::kDirectional) {
    const Vec3& u = light.to_light;  // a unit vector in Q2.30 (prepare_lights): fits int32
    *l = {int32_t(u.x), int32_t(u.y), int32_t(u.z)};
    *atten = kOne24;
    return true;
  }
  const Vec3 d = light.position - p;  // Q16.16, |d_i| <= 2^31: each square fits, so does the sum
  const uint64_t r2 = uint64_t(d.x * d.x) + uint64_t(d.y * d.y) + uint64_t(d.z * d.z);  // Q32.32
  Vec3i u = narrow(d);
  if (r2 == 0 || !normalize_fast(u)) return false;
  // 1 / r^2 = 2^32 / r2 = y^2 2^(32 - 2e); in Q8.24 that is y^2 >> (2e - 56), and 2e - 56 >= 6.
  const Rsqrt r = rsqrt(r2);
  const int k = 2 * r.e - 56;
  const uint64_t a = k >= 64 ? 0 : (uint64_t{r.y} * r.y) >> k;
  *atten = a > uint64_t(INT32_MAX) ? INT32_MAX : int32_t(a);
  if (light.type == LightType::kSpot) *atten = spot_attenuate(light, u.x, u.y, u.z, *atten);
  *l = u;
  return true;
}

// 2 (N.L) N_i - L_i, clamped to [-1, 1] (|R| = 1; rounding may step past it).
inline int32_t reflect_component(int32_t n, int32_t cos_in, int32_t l) {
  const int64_t r = ((int64_t{n} * cos_in) >> 29) - l;
  return clamp_unit_q30(r);
}

// The fast tier's vector arithmetic for model_terms (model_terms.h): int32 vectors, unit ones in
// Q2.30 from normalize_fast, cos^n from the material's table (power_of).
struct FastOps {
  using Vector = Vec3i;
  using Power = PowerTable;
  static int32_t dot(const Vec3i& a, const Vec3i& b) { return dot_fast(a, b); }
  static Vec3i reflect(const Vec3i& n, const Vec3i& l, int32_t c) {
    return {reflect_component(n.x, c, l.x), reflect_component(n.y, c, l.y),
            reflect_component(n.z, c, l.z)};
  }
  // (L + V) / 2: the direction of L + V in int32. Normalised from the vector rather than by the
  // scalar form (N.L + N.V) / sqrt(2 + 2 L.V): at a grazing mirror angle L + V is tiny but exact
  // and normalize_fast's scaling keeps its direction, where 2 + 2 L.V loses it entirely to
  // cancellation (the stability report's grazing case).
  static Vec3i half_vector(const Vec3i& l, const Vec3i& v) {
    return {int32_t((int64_t{l.x} + v.x) >> 1), int32_t((int64_t{l.y} + v.y) >> 1),
            int32_t((int64_t{l.z} + v.z) >> 1)};
  }
  static int32_t lobe(const PowerTable& power, const Vec3i& a, const Vec3i& b) {
    const int32_t c = dot_fast(a, b);
    return c > 0 ? power_of(power, c) : 0;
  }
  static int32_t half_lobe(const PowerTable& power, const Vec3i& n, Vec3i h) {
    return normalize_fast(h) ? lobe(power, n, h) : 0;
  }
};

// A Q2.30 factor times a Q8.24 attenuation, in Q8.24, saturating.
inline int32_t attenuate_q24(int32_t factor, int32_t atten) {
  return atten == kOne24 ? factor >> 6 : saturate_i32((int64_t{factor} * atten) >> 30);
}

// a * b >> 24 for int32 operands: one 32 x 32 -> 64-bit multiply.
inline int64_t mul_q24(int32_t a, int32_t b) {
  return (int64_t{a} * int64_t{b}) >> 24;
}

// The Fresnel table of a baked pair at cos_in (Q2.30), channel c, Q8.24.
inline int32_t fresnel_at(const BakedPair& p, int32_t cos_in, int c) {
  const int64_t u = int64_t{cos_in} * (kBakedTableSize - 1);  // node j at cos = j / (N - 1)
  int32_t j = int32_t(u >> 30);
  j = j > kBakedTableSize - 2 ? kBakedTableSize - 2 : j;
  const int32_t f = int32_t(u - (int64_t{j} << 30));  // Q2.30, in [0, 1]
  const int64_t a = p.table[j][c], b = p.table[j + 1][c];
  return saturate_i32(a + (((b - a) * f) >> 30));
}

// What a kernel may assume of the scene's lights, chosen where the scene is known (the
// firmware's generated shade(), FixedPlan): kAny takes directional, point and spot lights;
// kDirectional directional ones only, so the per-light type test, light vector and attenuation
// fold away (the same bits as kAny on such lights); kWithDomes kAny's and dome lights
// (dome_terms.h), whose test the other two leave out of the light loop.
enum class LightSet : uint8_t { kAny, kDirectional, kWithDomes };

// The fast tier's colour arithmetic (sum_lights' Ops): a lit light's factors in Q8.24 (its
// cosine and lobe times the attenuation), each product with a Q8.24 coefficient in int64 and the
// sums in int64: every term is below 2^38 (a factor below 2^31, |coefficient| <= 2^31, shifted by
// 24), so 8 lights of two terms cannot overflow and nothing saturates before the end.
struct FastSum {
  using Acc = int64_t;
  struct Factors {
    int32_t diffuse, specular;  // Q8.24
  };
  static Factors factors(const FixedTerms& t, int32_t atten) {
    return {attenuate_q24(t.cos_in, atten), attenuate_q24(t.specular, atten)};
  }
  static bool dark(const Factors& f) { return f.specular == 0; }
  static void add(Acc& acc, int32_t factor, int32_t coefficient) {
    acc += mul_q24(factor, coefficient);
  }
  struct Step {
    int32_t cos_in;
  };
  static Step table_step(int32_t cos_in) { return {cos_in}; }
  static int32_t table_at(const BakedPair& p, const Step& s, int c) {
    return fresnel_at(p, s.cos_in, c);
  }
  static int32_t finish(Acc acc) { return saturate_i32(acc); }
};

// The lights' sum of a baked kernel at `position` (Q16.16), in Q8.24: each light's vector, the
// model's terms from it (`terms(l)`: the tier's, with its unit N and V) and the colour in the
// tier's arithmetic Ops (FastSum, or mcu_light_sum.h's McuSum). Shared by the fast and
// microcontroller tiers. Material: BakedMaterial, or any type with its fields whose pair[li] is a
// BakedPair (the firmware component's, whose pairs live beside it, one per light of its pack).
template <class Ops, BakedSpecular kSpec, bool kDiffuse, LightSet kLights, class Terms,
          class Material, class Dome = NoDomes>
Rgb24 sum_lights(const Vec3& position, const Material& m, const Lights& lights, const Terms& terms,
                 const Dome& dome = {}) {
  typename Ops::Acc acc[3] = {0, 0, 0};
  const auto light_vector = [&](const Light& light, Vec3i* l, int32_t* atten) {
    if constexpr (kLights == LightSet::kDirectional) {
      // As light_vector_fast, written out: inlined into the firmware's generated shade(), the
      // scene's constant light vectors fold into the code, which a shared helper keeps GCC 12
      // from doing (docs/performance-log.md).
      const Vec3& u = light.to_light;
      *l = {int32_t(u.x), int32_t(u.y), int32_t(u.z)};
      return true;
    } else {
      return light_vector_fast(light, position, l, atten);
    }
  };
  for_lit_lights<Vec3i, kLights == LightSet::kWithDomes>(
      lights, light_vector, terms,
      [&](uint32_t li, const FixedTerms& t, int32_t atten) {
        const typename Ops::Factors f = Ops::factors(t, atten);
        const BakedPair& p = m.pair[li];
        if constexpr (kDiffuse) {
          for (int c = 0; c < 3; ++c) Ops::add(acc[c], f.diffuse, p.kd[c]);
        }
        // A dark lobe (most of a shiny surface) adds exactly nothing.
        if (Ops::dark(f)) return;
        if constexpr (kSpec == BakedSpecular::kConstant) {
          for (int c = 0; c < 3; ++c) Ops::add(acc[c], f.specular, p.ks[c]);
        } else if constexpr (kSpec == BakedSpecular::kTable) {
          const typename Ops::Step step = Ops::table_step(t.fresnel_cos);
          for (int c = 0; c < 3; ++c) Ops::add(acc[c], f.specular, Ops::table_at(p, step, c));
        }
      },
      dome);
  return {Ops::finish(acc[0]), Ops::finish(acc[1]), Ops::finish(acc[2])};
}

// A dome's terms from the tier's unit N and V (Q2.30 int32), for sum_lights' kWithDomes.
template <Model kModel>
auto dome_of(const Vec3i& n, const Vec3i& v, const DomeLobe& lobe) {
  return [n, v, lobe](const Light& light, FixedTerms* t, int32_t* atten) {
    const int64_t nn[3] = {n.x, n.y, n.z}, vv[3] = {v.x, v.y, v.z};
    const int64_t u[3] = {light.to_light.x, light.to_light.y, light.to_light.z};
    return dome_terms_fixed<kModel>(nn, vv, u, lobe, t, atten);
  };
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse, LightSet kLights = LightSet::kAny,
          class Material = BakedMaterial>
Rgb24 shade_baked_fast(const ShadingInput& in, const Material& m, const PowerTable& power,
                       const Lights& lights) {
  Vec3i n = narrow(in.normal), v = narrow(in.eye - in.position);
  if (!normalize_fast(n) || !normalize_fast(v)) return {0, 0, 0};
  const auto terms = [&](const Vec3i& l) { return model_terms<kModel, FastOps>(n, l, v, power); };
  if constexpr (kLights == LightSet::kWithDomes) {
    return sum_lights<FastSum, kSpec, kDiffuse, kLights>(in.position, m, lights, terms,
                                                         dome_of<kModel>(n, v, m.dome));
  } else {
    return sum_lights<FastSum, kSpec, kDiffuse, kLights>(in.position, m, lights, terms);
  }
}

}  // namespace spectrast::spectral::fixed
