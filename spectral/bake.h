// The baked mode: direct lighting is linear in every spectrum, so the sums over wavelength are
// done once per (material, light) before the frame, on the reference's native grid:
//   K_d,l = sum_i E_li k_d,i w_i                      (3 numbers)
//   K_s,l = sum_i E_li k_s,i w_i                      (constant k_s: 3 numbers)
//   K_s,l(c_j) = sum_i E_li F_i(c_j) w_i              (Fresnel: a table over c = cos(phi_in))
// Per sample the cost is then independent of the spectral resolution.
//
// Where it is exact: the diffuse and the constant-k_s terms equal the reference up to float
// rounding. A Fresnel term is exact at the kBakedTableSize nodes c_j = j / (kBakedTableSize - 1)
// and linear in c between them; the largest relative error between nodes is measured by the tests
// (bake_test.cpp) and stays far below the 0.05 CIEDE2000 budget.
#pragma once

#include "spectral/kernels.h"

namespace spectrast::spectral {

inline constexpr int kBakedTableSize = 128;

enum class BakedSpecular : uint8_t { kNone, kConstant, kTable };

struct BakedPair {
  float kd[3];
  float ks[3];
  float table[kBakedTableSize][3];
};

struct BakedMaterial {
  Model model = Model::kLambert;
  BakedSpecular specular = BakedSpecular::kNone;
  bool has_diffuse = false;
  double shininess = 1;
  DomeLobe dome;
  uint32_t light_count = 0;
  BakedPair pair[kMaxLights];
};

// Bakes `material` against every light (lights.count of them, already prepared on the native
// grid `samples` in double).
void bake_material(const PreparedMaterial<double>& material, const PreparedLights<double>& lights,
                   const PreparedSamples<double>& samples, BakedMaterial* out);

BakedSpecular baked_specular_of(SpecularKind kind);

// K_s,l at incidence cosine c in [0, 1]: the table, linear between its nodes.
inline void baked_table_at(const BakedPair& p, float c, float k[3]) {
  const float u = c * (kBakedTableSize - 1);
  int j = int(u);
  j = j > kBakedTableSize - 2 ? kBakedTableSize - 2 : j;
  const float f = u - float(j);
  const float* a = p.table[j];
  const float* b = p.table[j + 1];
  for (int i = 0; i < 3; ++i) k[i] = a[i] + f * (b[i] - a[i]);
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
Xyz shade_baked(const ShadingInput<float>& in, const BakedMaterial& m,
                const PreparedLights<float>& lights) {
  V3<float> n = in.normal, v = in.eye - in.position;
  if (!normalize(n) || !normalize(v)) return {};
  float x = 0, y = 0, z = 0;
  for (uint32_t li = 0; li < lights.count; ++li) {
    LightTerms t;
    float atten;
    if (!terms_at<kModel>(lights.light[li], in.position, n, v, m.shininess, m.dome, &t, &atten))
      continue;
    const BakedPair& p = m.pair[li];
    const float cd = float(t.cos_in) * atten, cs = float(t.specular) * atten;
    if constexpr (kDiffuse) {
      const float* kd = in.kd_per_light != nullptr ? in.kd_per_light + 3 * li : p.kd;
      x += cd * kd[0];
      y += cd * kd[1];
      z += cd * kd[2];
    }
    if constexpr (kSpec == BakedSpecular::kConstant) {
      x += cs * p.ks[0];
      y += cs * p.ks[1];
      z += cs * p.ks[2];
    } else if constexpr (kSpec == BakedSpecular::kTable) {
      float k[3];
      baked_table_at(p, float(t.fresnel_cos), k);
      x += cs * k[0];
      y += cs * k[1];
      z += cs * k[2];
    }
  }
  return {double(x), double(y), double(z)};
}

Xyz shade_baked_general(const ShadingInput<float>& in, const BakedMaterial& m,
                        const PreparedLights<float>& lights);

}  // namespace spectrast::spectral
