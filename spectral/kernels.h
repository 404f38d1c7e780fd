// Per-sample shading kernels. Each is a template specialised at compile time on the lighting
// model, the kind of k_s and whether there is a diffuse term, so a Lambert surface runs no
// specular code and a constant k_s no Fresnel. `shade_*_general` take the same inputs and branch
// at run time on everything: the baseline that `--no-specialize` measures against.
//
//   spectral (reference: T = double on the native grid; sampled: T = float on N bands):
//     I_i = sum_l E_li (k_d,i cos_l + k_s,i(cos_l) s_l) a_l,    XYZ = sum_i I_i w_i
//   baked (float): XYZ = sum_l a_l (cos_l K_d,l + s_l K_s,l(cos_l))      (bake.h)
// with cos_l = N.L, s_l the Phong or Blinn term, a_l the 1/r^2 of a point light (times a spot's
// cone factor, spot.h; 1 otherwise), and k_s taken at N.L. A dome light (dome.h) puts its
// diffuse factor in cos_l and its lobe integral in s_l, with k_s taken at N.V.
#pragma once

#include "spectral/dome.h"
#include "spectral/prepared.h"
#include "spectral/spot.h"

namespace spectrast::spectral {

template <class T>
struct ShadingInput {
  V3<T> position;
  V3<T> normal;  // interpolated, any length (zero gives black)
  V3<T> eye;
  // A textured material's k_d here (texture_kd.h), null for the material's own: per spectral
  // sample in the spectral kernels; K_d,l per light, 3 each, in the baked ones (bake.h).
  const T* kd_samples = nullptr;
  const T* kd_per_light = nullptr;
};

// Unit vector to the light and its attenuation; false when the point is at the light.
template <class T>
inline bool light_direction(const PreparedLight<T>& light, V3<T> p, V3<T>* l, T* atten) {
  if (light.type == LightType::kDirectional) {
    *l = light.to_light;
    *atten = T(1);
    return true;
  }
  V3<T> d = light.position - p;
  const T r2 = dot(d, d);
  if (!normalize(d)) return false;
  *l = d;
  *atten = T(1) / r2;
  if (light.type == LightType::kSpot)
    *atten = *atten * spot_falloff(dot(d, light.to_light), light.spot_scale, light.spot_offset);
  return true;
}

// One light's terms at a point (unit n and v) and its attenuation: a dome's (dome.h), or from
// the light's direction (light_direction, light_terms); false where the light adds nothing.
template <Model kModel, class T>
inline bool terms_at(const PreparedLight<T>& light, V3<T> p, V3<T> n, V3<T> v, double shininess,
                     const DomeLobe& dome, LightTerms* t, T* atten) {
  if (light.type == LightType::kDome) {
    *atten = T(1);
    *t = dome_terms<kModel>(n, light.to_light, v, dome);
    return t->cos_in > 0;
  }
  V3<T> l;
  if (!light_direction(light, p, &l, atten)) return false;
  *t = light_terms<kModel>(n, l, v, shininess);
  return t->cos_in > 0;
}

template <class T, Model kModel, SpecularKind kSpec, bool kDiffuse>
Xyz shade_spectral(const ShadingInput<T>& in, const PreparedMaterial<T>& m,
                   const PreparedLights<T>& lights, const PreparedSamples<T>& s) {
  V3<T> n = in.normal, v = in.eye - in.position;
  if (!normalize(n) || !normalize(v)) return {};
  const T* kd = in.kd_samples != nullptr ? in.kd_samples : m.kd;
  T x = 0, y = 0, z = 0;
  for (uint32_t li = 0; li < lights.count; ++li) {
    const PreparedLight<T>& light = lights.light[li];
    LightTerms t;
    T atten;
    if (!terms_at<kModel>(light, in.position, n, v, m.shininess, m.dome, &t, &atten)) continue;
    const T cd = T(t.cos_in) * atten, cs = T(t.specular) * atten;
    for (uint32_t i = 0; i < s.count; ++i) {
      T r = 0;
      if constexpr (kDiffuse) r += kd[i] * cd;
      if constexpr (kSpec != SpecularKind::kNone)
        r += T(specular_at<kSpec>(m, i, t.fresnel_cos)) * cs;
      const T e = light.power[i] * r;
      x += e * s.wx[i];
      y += e * s.wy[i];
      z += e * s.wz[i];
    }
  }
  return {double(x), double(y), double(z)};
}

// The per-sample radiance I_i of the general kernel, written to out[0 .. samples): every term
// computed for `specular` (the material's declared kind) whatever the material needs.
template <class T>
void shade_spectral_radiance(const ShadingInput<T>& in, const PreparedMaterial<T>& m,
                             const PreparedLights<T>& lights, SpecularKind specular, T* out) {
  const uint32_t count = m.sample_count;
  for (uint32_t i = 0; i < count; ++i) out[i] = 0;
  V3<T> n = in.normal, v = in.eye - in.position;
  if (!normalize(n) || !normalize(v)) return;
  const T* kd = in.kd_samples != nullptr ? in.kd_samples : m.kd;
  for (uint32_t li = 0; li < lights.count; ++li) {
    const PreparedLight<T>& light = lights.light[li];
    LightTerms t;
    T atten;
    bool lit;
    switch (m.model) {
      case Model::kLambert:
        lit = terms_at<Model::kLambert>(light, in.position, n, v, m.shininess, m.dome, &t, &atten);
        break;
      case Model::kPhong:
        lit = terms_at<Model::kPhong>(light, in.position, n, v, m.shininess, m.dome, &t, &atten);
        break;
      default:
        lit = terms_at<Model::kBlinn>(light, in.position, n, v, m.shininess, m.dome, &t, &atten);
        break;
    }
    if (!lit) continue;
    const T cd = T(t.cos_in) * atten, cs = T(t.specular) * atten;
    for (uint32_t i = 0; i < count; ++i) {
      double ks = 0;
      switch (specular) {
        case SpecularKind::kNone:
          break;
        case SpecularKind::kConstant:
          ks = specular_at<SpecularKind::kConstant>(m, i, t.fresnel_cos);
          break;
        case SpecularKind::kSchlick:
          ks = specular_at<SpecularKind::kSchlick>(m, i, t.fresnel_cos);
          break;
        case SpecularKind::kDielectric:
          ks = specular_at<SpecularKind::kDielectric>(m, i, t.fresnel_cos);
          break;
        case SpecularKind::kConductor:
          ks = specular_at<SpecularKind::kConductor>(m, i, t.fresnel_cos);
          break;
      }
      out[i] += light.power[i] * (kd[i] * cd + T(ks) * cs);
    }
  }
}

template <class T>
Xyz shade_spectral_general(const ShadingInput<T>& in, const PreparedMaterial<T>& m,
                           const PreparedLights<T>& lights, const PreparedSamples<T>& s) {
  T radiance[kMaxSamples];
  shade_spectral_radiance(in, m, lights, m.declared_specular, radiance);
  T x = 0, y = 0, z = 0;
  for (uint32_t i = 0; i < s.count; ++i) {
    x += radiance[i] * s.wx[i];
    y += radiance[i] * s.wy[i];
    z += radiance[i] * s.wz[i];
  }
  return {double(x), double(y), double(z)};
}

}  // namespace spectrast::spectral
