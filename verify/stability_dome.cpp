// The stiff cases of a dome light (spectral/dome.h, spectral/fixed/dome_terms.h): the sharpest
// lobe, grazing views and a dome below the surface's horizon, in every mode and tier.
#include <cmath>

#include "verify/stability_cases.h"

namespace spectrast::verify::stability_support {
namespace {

Light dome_of(const platform::SpectralLibrary& lib, spectral::Vec3 axis) {
  Light l = light_of(lib, "CIE-D65", {-axis.x, -axis.y, -axis.z});
  l.type = spectral::LightType::kDome;
  return l;
}

constexpr const char* kModeNames[3] = {"reference", "sampled:16 float", "baked float"};

// The float plan of mode i (kModeNames' order) among stability_support::plans' own.
const spectral::FramePlan& mode_plan(const Plans& p, int i) {
  return i == 0 ? *p.reference : (i == 1 ? *p.sampled : *p.baked);
}

}  // namespace

void dome_cases(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material white;
  white.kd = spectral::Spectrum::constant(1);
  Material sharp;
  sharp.model = Model::kBlinn;
  sharp.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0.5), {}};
  sharp.shininess = 1e6;
  Material glossy = sharp;
  glossy.model = Model::kPhong;
  glossy.shininess = 1000;
  const Light up = dome_of(lib, {0, 0, 1});
  const Plans w = plans(lib, white, up), s = plans(lib, sharp, up), g = plans(lib, glossy, up);
  const Plans below = plans(lib, sharp, dome_of(lib, {0, 0, -1}));
  const Plans side = plans(lib, white, dome_of(lib, {1, 0, 0}));
  const auto head_on = input({0, 0, 1}, {0, 0, 5});
  for (int i = 0; i < 3; ++i) {
    const std::string mode = kModeNames[i];
    const double y_white = mode_plan(w, i).shade(0, head_on).y;
    // n = 1e6, the mirror direction at the dome's centre: k_s 8 / (n + 1) of the white (dome.h).
    const double want = 0.5 * 8 / (1e6 + 1);
    const double got = mode_plan(s, i).shade(0, head_on).y / y_white;
    out.push_back(make("dome, Blinn n = 1e6 seen head-on: k_s 8 / (n + 1) (" + mode + ")",
                       "relative error", std::fabs(got / want - 1), i == 0 ? 1e-9 : 1e-6));
    // Grazing views: finite, non-negative and at most the head-on lobe.
    int bad = 0;
    const double head = mode_plan(g, i).shade(0, head_on).y;
    for (const double nv : {1e-7, 1e-5, 1e-3, 1e-2}) {
      const double y = mode_plan(g, i).shade(0, input({0, 0, 1}, {5, 0, 5 * nv})).y;
      bad += std::isfinite(y) && y >= 0 && y <= head * (1 + 1e-6) ? 0 : 1;
    }
    out.push_back(make("dome, Phong n = 1000, grazing view N.V 1e-7..1e-2 (" + mode + ")",
                       "finite, >= 0, <= head-on: violations", bad, 0));
    out.push_back(make("dome below the surface's horizon: black (" + mode + ")", "|Y|",
                       std::fabs(mode_plan(below, i).shade(0, head_on).y), 0));
    out.push_back(make("dome's horizon through the normal: half the white (" + mode + ")",
                       "|Y/Y_white - 1/2|",
                       std::fabs(mode_plan(side, i).shade(0, head_on).y / y_white - 0.5), 1e-6));
  }
  const struct {
    fx::FixedTier tier;
    const char* name;
  } tiers[] = {{fx::FixedTier::kExact, "baked fixed"},
               {fx::FixedTier::kMcu, "baked fixed-mcu (the fast tier past n = 1024)"}};
  for (const auto& [tier, name] : tiers) {
    const double want = 0.5 * 8 / (1e6 + 1);
    const double got = fixed_y(s, head_on, tier) / fixed_y(w, head_on, tier);
    out.push_back(
        make(std::string("dome, Blinn n = 1e6 seen head-on: k_s 8 / (n + 1) (") + name + ")",
             "|Y/Y_white - k_s 8 / (n + 1)|", std::fabs(got - want), 1e-6));
    out.push_back(make(std::string("dome below the surface's horizon: black (") + name + ")", "|Y|",
                       std::fabs(fixed_y(below, head_on, tier)), 0));
  }
}

}  // namespace spectrast::verify::stability_support
