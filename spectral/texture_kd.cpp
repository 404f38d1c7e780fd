#include "spectral/texture_kd.h"

namespace spectrast::spectral {

TextureLightGroups group_light_spectra(const PreparedLights<double>& lights, uint32_t samples) {
  // Each light's largest power and where: light l joins group g when its powers are
  // s = p_l / p_g (at g's peak) times g's, to 1e-12 of its own peak.
  double peak[kMaxLights] = {};
  uint32_t at[kMaxLights] = {};
  for (uint32_t l = 0; l < lights.count; ++l) {
    for (uint32_t i = 0; i < samples; ++i) {
      const double p = lights.light[l].power[i], a = p < 0 ? -p : p;
      if (a > peak[l]) peak[l] = a, at[l] = i;
    }
  }
  TextureLightGroups g;
  for (uint32_t l = 0; l < lights.count; ++l) {
    const double* p = lights.light[l].power;
    bool found = false;
    for (uint32_t k = 0; k < g.count && !found; ++k) {
      const uint32_t r = g.representative[k];
      const double* q = lights.light[r].power;
      const double s = peak[r] == 0 ? 0 : p[at[r]] / q[at[r]];
      found = peak[r] != 0 || peak[l] == 0;
      for (uint32_t i = 0; i < samples && found; ++i) {
        const double d = p[i] - s * q[i];
        found = (d < 0 ? -d : d) <= 1e-12 * peak[l];
      }
      if (found) g.group[l] = uint8_t(k), g.scale[l] = float(s);
    }
    if (!found) {
      g.group[l] = uint8_t(g.count);
      g.scale[l] = 1;
      g.representative[g.count++] = l;
    }
  }
  return g;
}

void bake_texel_responses(const SpectralTexture& tex, uint32_t first, uint32_t end,
                          const PreparedLights<double>& lights,
                          const PreparedSamples<double>& samples, const double* t,
                          const TextureLightGroups& groups, float* out) {
  for (uint32_t texel = first; texel < end; ++texel) {
    const float* c = tex.coeff + 3 * size_t(texel);
    double x[kMaxLights] = {}, y[kMaxLights] = {}, z[kMaxLights] = {};
    for (uint32_t i = 0; i < samples.count; ++i) {
      const double kd = sigmoid_polynomial_at<double>(c, t[i]);
      for (uint32_t g = 0; g < groups.count; ++g) {
        const double e = lights.light[groups.representative[g]].power[i] * kd;
        x[g] += e * samples.wx[i];
        y[g] += e * samples.wy[i];
        z[g] += e * samples.wz[i];
      }
    }
    float* o = out + 3 * size_t(groups.count) * texel;
    for (uint32_t g = 0; g < groups.count; ++g) {
      o[3 * g] = float(x[g]), o[3 * g + 1] = float(y[g]), o[3 * g + 2] = float(z[g]);
    }
  }
}

void texture_kd_per_light(const float* responses, const TextureLightGroups& groups,
                          uint32_t light_count, const TextureFootprint& f, float* kd) {
  float r[3 * kMaxLights];
  const uint32_t n = 3 * groups.count;
  for (uint32_t j = 0; j < n; ++j) r[j] = 0;
  for (int k = 0; k < f.count; ++k) {
    const float w = f.tap[k].weight;
    const float* p = responses + size_t(n) * f.tap[k].texel;
    for (uint32_t j = 0; j < n; ++j) r[j] += w * p[j];
  }
  for (uint32_t l = 0; l < light_count; ++l) {
    const float* g = r + 3 * groups.group[l];
    const float s = groups.scale[l];
    kd[3 * l] = s * g[0], kd[3 * l + 1] = s * g[1], kd[3 * l + 2] = s * g[2];
  }
}

}  // namespace spectrast::spectral
