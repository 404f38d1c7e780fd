// Scene spectra resolved onto one mode's spectral samples before the frame: per-sample XYZ
// weights, light powers (irradiance-normalised) and material values. Fixed capacity: the frame
// loop reads these and allocates nothing.
#pragma once

#include <cstdint>

#include "spectral/dome.h"
#include "spectral/geometry_terms.h"
#include "spectral/material.h"
#include "spectral/observer.h"

namespace spectrast::spectral {

inline constexpr uint32_t kMaxLights = 8;

template <class T>
struct PreparedSamples {
  uint32_t count = 0;
  T wx[kMaxSamples], wy[kMaxSamples], wz[kMaxSamples];
};

template <class T>
struct PreparedLight {
  LightType type = LightType::kDirectional;
  // Directional: unit vector towards the light; spot: minus its axis; dome: its axis.
  V3<T> to_light{0, 0, 1};
  V3<T> position{0, 0, 0};  // point and spot
  // Spot: the cone's falloff constants (spectral/spot.h).
  T spot_scale = 0, spot_offset = 1;
  T power[kMaxSamples];  // E_i: spectrum * irradiance scale, per sample
};

template <class T>
struct PreparedMaterial {
  Model model = Model::kLambert;
  SpecularKind specular = SpecularKind::kNone;           // what the shading needs
  SpecularKind declared_specular = SpecularKind::kNone;  // what the scene said (general kernel)
  bool has_diffuse = false;
  const SpectralTexture* kd_texture = nullptr;  // k_d per point instead of kd (texture_kd.h)
  double shininess = 1;
  DomeLobe dome;  // dome_lobe(model, shininess)
  uint32_t sample_count = 0;
  T kd[kMaxSamples];
  T ks_a[kMaxSamples];  // constant k_s, Schlick F0 or eta
  T ks_b[kMaxSamples];  // kappa
};

template <class T>
struct PreparedLights {
  uint32_t count = 0;
  PreparedLight<T> light[kMaxLights];
};

// k_s at one sample for incidence cosine c.
template <SpecularKind kKind, class T>
inline double specular_at(const PreparedMaterial<T>& m, uint32_t i, double c);

template <class T>
void prepare_samples(const SpectralSamples& s, PreparedSamples<T>* out);
template <class T>
void prepare_light(const Observer& o, const SpectralSamples& s, const Light& light,
                   PreparedLight<T>* out);
template <class T>
void prepare_material(const SpectralSamples& s, const Material& m, PreparedMaterial<T>* out);

}  // namespace spectrast::spectral

#include "spectral/prepared_impl.h"
