#include "spectral/bake.h"

namespace spectrast::spectral {
namespace {

template <SpecularKind kKind>
void bake_table(const PreparedMaterial<double>& m, const PreparedLight<double>& light,
                const PreparedSamples<double>& s, BakedPair* p) {
  for (int j = 0; j < kBakedTableSize; ++j) {
    const double c = double(j) / (kBakedTableSize - 1);
    double x = 0, y = 0, z = 0;
    for (uint32_t i = 0; i < s.count; ++i) {
      const double e = light.power[i] * specular_at<kKind>(m, i, c);
      x += e * s.wx[i];
      y += e * s.wy[i];
      z += e * s.wz[i];
    }
    p->table[j][0] = float(x);
    p->table[j][1] = float(y);
    p->table[j][2] = float(z);
  }
}

}  // namespace

BakedSpecular baked_specular_of(SpecularKind kind) {
  switch (kind) {
    case SpecularKind::kNone:
      return BakedSpecular::kNone;
    case SpecularKind::kConstant:
      return BakedSpecular::kConstant;
    default:
      return BakedSpecular::kTable;
  }
}

void bake_material(const PreparedMaterial<double>& m, const PreparedLights<double>& lights,
                   const PreparedSamples<double>& s, BakedMaterial* out) {
  out->model = m.model;
  out->specular = baked_specular_of(m.specular);
  out->has_diffuse = m.has_diffuse;
  out->shininess = m.shininess;
  out->dome = m.dome;
  out->light_count = lights.count;
  for (uint32_t li = 0; li < lights.count; ++li) {
    const PreparedLight<double>& light = lights.light[li];
    BakedPair& p = out->pair[li];
    double d[3] = {0, 0, 0}, k[3] = {0, 0, 0};
    for (uint32_t i = 0; i < s.count; ++i) {
      const double e = light.power[i];
      d[0] += e * m.kd[i] * s.wx[i];
      d[1] += e * m.kd[i] * s.wy[i];
      d[2] += e * m.kd[i] * s.wz[i];
      k[0] += e * m.ks_a[i] * s.wx[i];
      k[1] += e * m.ks_a[i] * s.wy[i];
      k[2] += e * m.ks_a[i] * s.wz[i];
    }
    const bool specular = m.specular != SpecularKind::kNone;
    for (int c = 0; c < 3; ++c) {
      p.kd[c] = float(d[c]);
      p.ks[c] = specular ? float(k[c]) : 0.0f;
    }
    switch (m.specular) {
      case SpecularKind::kSchlick:
        bake_table<SpecularKind::kSchlick>(m, light, s, &p);
        break;
      case SpecularKind::kDielectric:
        bake_table<SpecularKind::kDielectric>(m, light, s, &p);
        break;
      case SpecularKind::kConductor:
        bake_table<SpecularKind::kConductor>(m, light, s, &p);
        break;
      default:  // constant k_s (or none): the table holds K_s flat, for the general kernel
        for (int j = 0; j < kBakedTableSize; ++j) {
          for (int c = 0; c < 3; ++c) {
            p.table[j][c] = m.specular == SpecularKind::kNone ? 0.0f : p.ks[c];
          }
        }
        break;
    }
  }
}

Xyz shade_baked_general(const ShadingInput<float>& in, const BakedMaterial& m,
                        const PreparedLights<float>& lights) {
  // Every term computed, whatever the material needs; zero coefficients just multiply out.
  switch (m.model) {
    case Model::kLambert:
      return shade_baked<Model::kLambert, BakedSpecular::kTable, true>(in, m, lights);
    case Model::kPhong:
      return shade_baked<Model::kPhong, BakedSpecular::kTable, true>(in, m, lights);
    case Model::kBlinn:
      return shade_baked<Model::kBlinn, BakedSpecular::kTable, true>(in, m, lights);
  }
  return {};
}

}  // namespace spectrast::spectral
