// Template definitions for prepared.h.
#pragma once

#include "spectral/fresnel.h"
#include "spectral/spot.h"

namespace spectrast::spectral {

template <SpecularKind kKind, class T>
inline double specular_at(const PreparedMaterial<T>& m, uint32_t i, double c) {
  if constexpr (kKind == SpecularKind::kConstant) {
    return double(m.ks_a[i]);
  } else if constexpr (kKind == SpecularKind::kSchlick) {
    return fresnel_schlick(c, double(m.ks_a[i]));
  } else if constexpr (kKind == SpecularKind::kDielectric) {
    return fresnel_dielectric(c, double(m.ks_a[i]));
  } else if constexpr (kKind == SpecularKind::kConductor) {
    return fresnel_conductor(c, double(m.ks_a[i]), double(m.ks_b[i]));
  } else {
    return 0.0;
  }
}

template <class T>
void prepare_samples(const SpectralSamples& s, PreparedSamples<T>* out) {
  out->count = s.count();
  for (uint32_t i = 0; i < s.count(); ++i) {
    out->wx[i] = T(s[i].weight.x);
    out->wy[i] = T(s[i].weight.y);
    out->wz[i] = T(s[i].weight.z);
  }
}

template <class T>
void prepare_light(const Observer& o, const SpectralSamples& s, const Light& light,
                   PreparedLight<T>* out) {
  out->type = light.type;
  V3<double> to_light{-light.direction.x, -light.direction.y, -light.direction.z};
  normalize(to_light);
  out->to_light = {T(to_light.x), T(to_light.y), T(to_light.z)};
  out->position = {T(light.position.x), T(light.position.y), T(light.position.z)};
  if (light.type == LightType::kSpot) {
    const SpotCone cone = spot_cone(light.cos_inner, light.cos_outer);
    out->spot_scale = T(cone.scale);
    out->spot_offset = T(cone.offset);
  }
  const double k = irradiance_scale(o, light.spectrum, light.irradiance);
  for (uint32_t i = 0; i < s.count(); ++i) out->power[i] = T(k * s.light_value(light.spectrum, i));
}

template <class T>
void prepare_material(const SpectralSamples& s, const Material& m, PreparedMaterial<T>* out) {
  out->model = m.model;
  out->shininess = m.shininess;
  out->dome = dome_lobe(m.model, m.shininess);
  const bool no_specular = m.model == Model::kLambert || m.ks.kind == SpecularKind::kNone ||
                           (m.ks.kind == SpecularKind::kConstant && m.ks.a.is_zero());
  out->specular = no_specular ? SpecularKind::kNone : m.ks.kind;
  out->declared_specular = m.ks.kind;
  out->has_diffuse = !m.kd.is_zero() || m.kd_texture != nullptr;
  out->kd_texture = m.kd_texture;
  out->sample_count = s.count();
  for (uint32_t i = 0; i < s.count(); ++i) {
    out->kd[i] = T(s.material_value(m.kd, i));
    out->ks_a[i] = T(s.material_value(m.ks.a, i));
    out->ks_b[i] = T(s.material_value(m.ks.b, i));
  }
}

}  // namespace spectrast::spectral
