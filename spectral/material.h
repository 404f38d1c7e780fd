// Surfaces and lights as the brief defines them (Arsenyuk & Romanyuk, after Foley et al., Phong
// 1975 and Blinn 1977). k_d(lambda) is the surface's own colour; k_s(lambda, phi_in) carries the
// light's colour and depends on the angle of incidence through Fresnel reflectance.
#pragma once

#include <cstdint>

#include "spectral/spectrum.h"

namespace spectrast::spectral {

enum class Model : uint8_t { kLambert, kPhong, kBlinn };

enum class SpecularKind : uint8_t {
  kNone,        // no specular term (a Lambert surface, or k_s = 0)
  kConstant,    // k_s(lambda): a spectrum, no angular dependence
  kSchlick,     // F0(lambda) + (1 - F0)(1 - cos)^5
  kDielectric,  // exact Fresnel, real eta(lambda)
  kConductor,   // exact Fresnel, eta(lambda) + i kappa(lambda)
};

struct Specular {
  SpecularKind kind = SpecularKind::kNone;
  Spectrum a = Spectrum::constant(0);  // constant: k_s; Schlick: F0; dielectric/conductor: eta
  Spectrum b = Spectrum::constant(0);  // conductor: kappa
};

struct SpectralTexture;  // texture_kd.h

struct Material {
  Model model = Model::kLambert;
  Spectrum kd = Spectrum::constant(0);
  // When set, k_d varies over the surface: the texture's spectrum at the point's texture
  // coordinates (texture_kd.h), and kd above is not used.
  const SpectralTexture* kd_texture = nullptr;
  Specular ks{};
  double shininess = 1;  // n, 1 to 1e6
};

struct Vec3 {
  double x, y, z;
};

// kDome: uniform radiance from the half of the sky around an axis (a hemisphere light is a sky
// dome and a ground dome, an ambient light two domes of one spectrum; dome.h).
enum class LightType : uint8_t { kDirectional, kPoint, kSpot, kDome };

struct Light {
  LightType type = LightType::kDirectional;
  // Directional: the direction the light travels; spot: its axis; dome: minus its axis (so the
  // dome's centre lies towards -direction, as a directional light's source does).
  Vec3 direction{0, 0, -1};
  Vec3 position{0, 0, 0};  // point and spot
  // Spot: the cosines of the cone's half angles, inner above outer (KHR_lights_punctual's
  // default angles 0 and 45 degrees): a point light within inner, dark past outer, between them
  // the smooth falloff of spot_falloff (spot.h).
  double cos_inner = 1, cos_outer = 0.70710678118654752;
  Spectrum spectrum = Spectrum::constant(1);
  // Y of a white Lambertian surface lit head-on (at distance 1 for a point light, which falls
  // off as 1/r^2 beyond): the spectrum is scaled to meet it (observer.h irradiance_scale).
  double irradiance = 1;
};

}  // namespace spectrast::spectral
