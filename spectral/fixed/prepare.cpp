#include "spectral/fixed/prepare.h"

#include <algorithm>

namespace spectrast::spectral::fixed {
namespace {

Vec3 to_q30(V3<float> v) {
  return {to_fixed(v.x, 30), to_fixed(v.y, 30), to_fixed(v.z, 30)};
}
Vec3 to_q16(V3<float> v) {
  return {to_fixed(v.x, 16), to_fixed(v.y, 16), to_fixed(v.z, 16)};
}

double rgb_peak(const Mat3& m, double exposure, const float xyz[3]) {
  const Xyz rgb = m * Xyz{xyz[0], xyz[1], xyz[2]};
  return std::max(__builtin_fabs(rgb.x), std::max(__builtin_fabs(rgb.y), __builtin_fabs(rgb.z))) *
         exposure;
}

float light_weight(const PreparedLights<double>& lights, const PreparedSamples<double>& s,
                   uint32_t l, uint32_t i, int axis) {
  const double e = lights.light[l].power[i];
  return float(e * (axis == 0 ? s.wx[i] : (axis == 1 ? s.wy[i] : s.wz[i])));
}

void rgb_q24(const Mat3& m, double exposure, const float xyz[3], int32_t out[3]) {
  const Xyz rgb = m * Xyz{xyz[0], xyz[1], xyz[2]};
  out[0] = to_fixed(rgb.x * exposure, 24);
  out[1] = to_fixed(rgb.y * exposure, 24);
  out[2] = to_fixed(rgb.z * exposure, 24);
}

double specular_of(const PreparedMaterial<double>& m, uint32_t i, double c) {
  switch (m.specular) {
    case SpecularKind::kSchlick:
      return specular_at<SpecularKind::kSchlick>(m, i, c);
    case SpecularKind::kDielectric:
      return specular_at<SpecularKind::kDielectric>(m, i, c);
    case SpecularKind::kConductor:
      return specular_at<SpecularKind::kConductor>(m, i, c);
    case SpecularKind::kConstant:
      return m.ks_a[i];
    case SpecularKind::kNone:
      break;
  }
  return 0.0;
}

}  // namespace

uint32_t shininess_q8(double n) {
  const double q = n * 256.0 + 0.5;
  return q >= 4294967295.0 ? 0xffffffffu : (q < 256 ? 256u : uint32_t(q));
}

void prepare_lights(const PreparedLights<double>& lights, Lights* out) {
  out->count = lights.count;
  for (uint32_t i = 0; i < lights.count; ++i) {
    const PreparedLight<double>& l = lights.light[i];
    out->light[i].type = l.type;
    out->light[i].to_light =
        to_q30({float(l.to_light.x), float(l.to_light.y), float(l.to_light.z)});
    out->light[i].position =
        to_q16({float(l.position.x), float(l.position.y), float(l.position.z)});
    out->light[i].spot_scale = l.type == LightType::kSpot ? to_fixed(l.spot_scale, 20) : 0;
    out->light[i].spot_offset = l.type == LightType::kSpot ? to_fixed(l.spot_offset, 20) : 0;
  }
}

void prepare_baked(const spectral::BakedMaterial& b, const Mat3& m, double exposure,
                   BakedMaterial* out) {
  out->model = b.model;
  out->specular = b.specular;
  out->has_diffuse = b.has_diffuse;
  out->shininess_q8 = shininess_q8(b.shininess);
  out->dome = dome_lobe(b.model, out->shininess_q8);
  for (uint32_t l = 0; l < b.light_count; ++l) {
    rgb_q24(m, exposure, b.pair[l].kd, out->pair[l].kd);
    rgb_q24(m, exposure, b.pair[l].ks, out->pair[l].ks);
    for (int j = 0; j < kBakedTableSize; ++j) {
      rgb_q24(m, exposure, b.pair[l].table[j], out->pair[l].table[j]);
    }
  }
}

void prepare_sampled(const PreparedMaterial<double>& m, SampledMaterial* out, uint32_t count) {
  out->model = m.model;
  out->specular = m.specular;
  out->has_diffuse = m.has_diffuse;
  out->shininess_q8 = shininess_q8(m.shininess);
  out->dome = dome_lobe(m.model, out->shininess_q8);
  out->count = count;
  for (uint32_t i = 0; i < count; ++i) {
    out->kd[i] = to_fixed(m.kd[i], 30);
    out->ks[i] = to_fixed(m.ks_a[i], 30);
    for (int j = 0; j < kFresnelNodes; ++j) {
      out->fresnel[i][j] = to_fixed(specular_of(m, i, double(j) / (kFresnelNodes - 1)), 30);
    }
  }
}

double baked_peak(const spectral::BakedMaterial& b, const Mat3& m, double exposure) {
  double peak = 0;
  for (uint32_t l = 0; l < b.light_count; ++l) {
    peak = std::max(
        peak, std::max(rgb_peak(m, exposure, b.pair[l].kd), rgb_peak(m, exposure, b.pair[l].ks)));
    for (int j = 0; j < kBakedTableSize; ++j)
      peak = std::max(peak, rgb_peak(m, exposure, b.pair[l].table[j]));
  }
  return peak;
}

double sampled_lights_peak(const PreparedLights<double>& lights, const PreparedSamples<double>& s,
                           const Mat3& m, double exposure) {
  double peak = 0;
  for (uint32_t l = 0; l < lights.count; ++l) {
    for (uint32_t i = 0; i < s.count; ++i) {
      const float xyz[3] = {light_weight(lights, s, l, i, 0), light_weight(lights, s, l, i, 1),
                            light_weight(lights, s, l, i, 2)};
      peak = std::max(peak, rgb_peak(m, exposure, xyz));
    }
  }
  return peak;
}

int range_shift_for(double peak) {
  if (!(peak < 1e300)) return kMaxRangeShift;  // also NaN
  int s = 0;
  double scaled = peak * 16777216.0;  // Q8.24; halving is exact
  for (; s < kMaxRangeShift && scaled >= 2147483647.0; ++s) scaled *= 0.5;
  return s;
}

Rgb24 restore_range(const Rgb24& c, int shift) {
  if (shift == 0) return c;
  const auto up = [shift](int32_t v) {
    if (shift >= 31) return v > 0 ? INT32_MAX : (v < 0 ? INT32_MIN : 0);
    return saturate_i32(int64_t{v} * (int64_t{1} << shift));  // |v| 2^shift < 2^62
  };
  return {up(c.r), up(c.g), up(c.b)};
}

void prepare_sampled_lights(const PreparedLights<double>& lights, const PreparedSamples<double>& s,
                            const Mat3& m, double exposure, SampledLights* out) {
  out->count = lights.count;
  out->samples = s.count;
  for (uint32_t l = 0; l < lights.count; ++l) {
    for (uint32_t i = 0; i < s.count; ++i) {
      const float xyz[3] = {light_weight(lights, s, l, i, 0), light_weight(lights, s, l, i, 1),
                            light_weight(lights, s, l, i, 2)};
      rgb_q24(m, exposure, xyz, out->weight[l][i]);
    }
  }
}

ShadingInput to_fixed(const spectral::ShadingInput<float>& in) {
  return {to_q16(in.position), to_q16(in.normal), to_q16(in.eye)};
}

Xyz xyz_of(const Rgb24& rgb, const Mat3& xyz_from_rgb, double exposure) {
  const Xyz linear{from_fixed(rgb.r, 24) / exposure, from_fixed(rgb.g, 24) / exposure,
                   from_fixed(rgb.b, 24) / exposure};
  return xyz_from_rgb * linear;
}

}  // namespace spectrast::spectral::fixed
