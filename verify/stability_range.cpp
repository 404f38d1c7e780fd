// Irradiance far beyond the display's range: float keeps Y = irradiance, and every fixed-point
// tier saturates each channel towards the sign of its true value (spectral/fixed/prepare.h's range
// shift), never wraps, falls or flips sign.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verify/stability_cases.h"

namespace spectrast::verify::stability_support {
namespace {

void white_ramp(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material white;
  white.kd = spectral::Spectrum::constant(1);
  double worst_float = 0, wraps = 0, previous = -1;
  for (int decade = -6; decade <= 9; ++decade) {
    const double e = std::pow(10.0, decade);
    const Plans p = plans(lib, white, light_of(lib, "CIE-D65", {0, 0, -1}, e));
    const auto in = input({0, 0, 1}, {0, 0, 5});
    worst_float = std::max(worst_float, std::fabs(p.baked->shade(0, in).y / e - 1));
    const fx::Rgb24 q = p.fixed->shade(0, fx::to_fixed(in));
    if (q.g < 0 || double(q.g) < previous) ++wraps;  // saturates, never wraps or falls
    previous = q.g;
  }
  out.push_back(make("irradiance 1e-6..1e9, baked float: Y = irradiance", "relative error",
                     worst_float, 1e-6));
  out.push_back(make("irradiance 1e-6..1e9, baked fixed: saturates, never wraps", "wraps or falls",
                     wraps, 0));
}

// How far a fixed-point output is from the float one clamped to Q8.24's range, relative to the
// larger of 1 and the clamped value: 0 for a channel saturated the right way, 2 for one flipped.
double range_error(const fx::Rgb24& q, const spectral::Xyz& rgb) {
  const double want[3] = {rgb.x, rgb.y, rgb.z};
  const int32_t got[3] = {q.r, q.g, q.b};
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const double clamped = std::clamp(want[c], -128.0, 128.0);
    const double error = std::fabs(fx::from_fixed(got[c], 24) - clamped);
    worst = std::max(worst, error / std::max(1.0, std::fabs(clamped)));
  }
  return std::isfinite(worst) ? worst : INFINITY;
}

// The defect this guards against: a Phong TCS08 sphere (Schlick 0.04, n = 30) under F11 at 1e9
// in sampled:16 fixed gave G and B of -128, its bands' weights of either sign each clipped.
void bright_phong(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material m;
  m.model = Model::kPhong;
  m.kd = spectral::Spectrum::table(lib.find("CIE-TCS08")->view());
  m.ks = {SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
  m.shininess = 30;
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  const double s = 1 / std::sqrt(1.25);
  // Head-on, in the highlight, and near the terminator.
  const spectral::ShadingInput<float> inputs[3] = {input({0, 0, 1}, {0, 0, 5}),
                                                   input({0.5 * s, 0, s}, {0, 0, 5}),
                                                   input({0.99, 0, 0.14}, {0, 0, 5})};
  struct Tier {
    const char* name;
    ModeSpec mode;
    fx::FixedTier tier;
  };
  const Tier tiers[] = {
      {"baked fixed", {Mode::kBaked, 0}, fx::FixedTier::kExact},
      {"baked fast tier (fixed-mcu past n = 1024)", {Mode::kBaked, 0}, fx::FixedTier::kFast},
      {"baked fixed-mcu", {Mode::kBaked, 0}, fx::FixedTier::kMcu},
      {"sampled:1 fixed", {Mode::kSampled, 1}, fx::FixedTier::kExact},
      {"sampled:4 fixed", {Mode::kSampled, 4}, fx::FixedTier::kExact},
      {"sampled:16 fixed", {Mode::kSampled, 16}, fx::FixedTier::kExact},
      {"sampled:95 fixed", {Mode::kSampled, 95}, fx::FixedTier::kExact}};
  for (const Tier& t : tiers) {
    double worst = 0;
    for (double e : {1.0, 1e2, 1e4, 1e6, 1e8, 1e9, 1e10}) {
      const Light l = light_of(lib, "CIE-F11", {-0.3, -0.4, -1}, e);
      spectral::FramePlan plan;
      plan.build(lib.observer(), &m, 1, &l, 1, t.mode, true);
      fx::FixedPlan fixed;
      fixed.build(plan, to_rgb, 1.0, true, t.tier);
      for (const auto& in : inputs)
        worst = std::max(worst,
                         range_error(fixed.shade(0, fx::to_fixed(in)), to_rgb * plan.shade(0, in)));
    }
    char name[160];
    std::snprintf(name, sizeof name,
                  "irradiance 1..1e10, Phong TCS08 under F11, %s: saturates towards the sign",
                  t.name);
    out.push_back(make(name, "RGB off clamped float RGB, relative", worst, 1e-3));
  }
}

}  // namespace

void range_cases(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  white_ramp(lib, out);
  bright_phong(lib, out);
}

}  // namespace spectrast::verify::stability_support
