// A texture of reflectance: k_d(lambda) per texel as the three coefficients of Jakob and Hanika's
// sigmoid polynomial (rgb_uplift.h), uplifted from the texel's linear RGB when it was loaded, in
// a mip chain (texture.h). Blending texels blends their spectra: a lookup's k_d is
//   k_d(lambda) = sum_taps w_t S(c_t(lambda)),
// which is itself no sigmoid polynomial; so each mode takes it where it is exact:
//   - reference and sampled evaluate it at every spectral sample's wavelength (a band's centre in
//     sampled: the band average of a smooth spectrum, to the error docs/accuracy.md states);
//   - baked, whose diffuse term is linear in k_d, precomputes per texel and per light spectrum
//     the colour response R_t,g = sum_i E_g,i S(c_t(lambda_i)) w_i on the plan's samples, and
//     blends the responses: K_d,l = k_l sum_taps w_t R_t,g(l), equal to the reference's sum up
//     to rounding (a light l is k_l times its group's spectrum g).
// Freestanding: views over arrays the host (or flash) owns.
#pragma once

#include <cstdint>

#include "spectral/observer.h"
#include "spectral/prepared.h"
#include "spectral/rgb_uplift.h"
#include "spectral/texture.h"

namespace spectrast::spectral {

struct SpectralTexture {
  TextureShape shape;
  const float* coeff = nullptr;  // 3 per texel, c0 c1 c2 of t = (nm - 360) / 470 (rgb_uplift.h)
};

// The largest |c2| stored: a grey's coefficients are infinite at black and white (rgb_uplift.h),
// and S(1e30) is 1 to float precision.
inline constexpr float kMaxTextureCoefficient = 1e30f;

// S(c0 t^2 + c1 t + c2) in T, finite for every stored coefficient.
template <class T>
inline T sigmoid_polynomial_at(const float* c, T t) {
  const T x = (T(c[0]) * t + T(c[1])) * t + T(c[2]);
  if (x > T(1e18)) return T(1);  // where 1 + x^2 rounds to x^2 in double, or overflows float
  if (x < T(-1e18)) return T(0);
  return T(0.5) + x / (T(2) * sqrt_t(T(1) + x * x));
}

// The largest value over 360-830 nm (t in [0, 1]) of S(c0 t^2 + c1 t + c2): S is increasing, so
// it is S at the quadratic's largest value there, at an end or at its vertex -c1 / (2 c0).
inline double sigmoid_polynomial_peak(const float* c) {
  const auto x = [c](double t) { return (double(c[0]) * t + c[1]) * t + c[2]; };
  double top = x(0) > x(1) ? x(0) : x(1);
  if (c[0] < 0) {
    const double vertex = -double(c[1]) / (2 * double(c[0]));
    if (vertex > 0 && vertex < 1 && x(vertex) > top) top = x(vertex);
  }
  if (top > 1e18) return 1;
  if (top < -1e18) return 0;
  return 0.5 + top / (2 * sqrt_t(1 + top * top));
}

// The uplift's t of a wavelength.
inline double uplift_t(double nm) {
  return (nm - kUpliftLoNm) / (kUpliftHiNm - kUpliftLoNm);
}

// k_d at `count` samples whose uplift t are t[i], blended over the footprint.
template <class T>
void texture_kd(const SpectralTexture& tex, const TextureFootprint& f, const T* t, uint32_t count,
                T* kd) {
  for (uint32_t i = 0; i < count; ++i) kd[i] = 0;
  for (int k = 0; k < f.count; ++k) {
    if (f.tap[k].weight == 0) continue;
    const float* c = tex.coeff + 3 * size_t(f.tap[k].texel);
    const T w = T(f.tap[k].weight);
    for (uint32_t i = 0; i < count; ++i) kd[i] += w * sigmoid_polynomial_at<T>(c, t[i]);
  }
}

// Baked: which light spectra the responses are computed for. Light l's power is
// scale[l] times that of light representative[group[l]].
struct TextureLightGroups {
  uint32_t count = 0;
  uint32_t representative[kMaxLights] = {};
  uint8_t group[kMaxLights] = {};
  float scale[kMaxLights] = {};
};

// Groups lights whose powers on the samples are proportional (to 1e-12 of their largest).
TextureLightGroups group_light_spectra(const PreparedLights<double>& lights, uint32_t samples);

// The responses R_t,g of texels [first, end), 3 floats each per group, written to
// out[3 * (groups.count * t + g) + c].
void bake_texel_responses(const SpectralTexture& tex, uint32_t first, uint32_t end,
                          const PreparedLights<double>& lights,
                          const PreparedSamples<double>& samples, const double* t,
                          const TextureLightGroups& groups, float* out);

// K_d,l of every light (3 floats each, into kd[3 * l + c]) blended over the footprint.
void texture_kd_per_light(const float* responses, const TextureLightGroups& groups,
                          uint32_t light_count, const TextureFootprint& f, float* kd);

}  // namespace spectrast::spectral
