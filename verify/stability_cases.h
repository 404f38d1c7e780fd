// What the stiff and extreme cases (stability.cpp, stability_range.cpp) share: one material under
// one light planned in every mode and fixed-point tier, a shading input at the origin, and a
// case's verdict.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/spectral_data.h"
#include "spectral/fixed/fixed_plan.h"
#include "spectral/frame_plan.h"
#include "verify/stability.h"

namespace spectrast::verify::stability_support {

namespace fx = spectral::fixed;
using spectral::Light;
using spectral::Material;
using spectral::Mode;
using spectral::Model;
using spectral::ModeSpec;
using spectral::SpecularKind;

struct Plans {
  std::unique_ptr<spectral::FramePlan> reference, sampled, baked, baked_for_fixed;
  std::unique_ptr<fx::FixedPlan> fixed, fast, mcu;  // the exact, fast and microcontroller tiers
  spectral::Mat3 to_rgb, to_xyz;                    // sRGB primaries, exposure 1
};

// The reference, sampled:16 and baked plans, and the three fixed tiers of the baked one.
Plans plans(const platform::SpectralLibrary& lib, const Material& m, const Light& l);

// A point at the origin with normal n seen from eye.
spectral::ShadingInput<float> input(spectral::V3<double> n, spectral::V3<double> eye);

const fx::FixedPlan& tier_plan(const Plans& p, fx::FixedTier tier);
// Y of a fixed tier's output (display RGB back to XYZ).
double fixed_y(const Plans& p, const spectral::ShadingInput<float>& in,
               fx::FixedTier tier = fx::FixedTier::kExact);

// Holds when worst is finite and at most tolerance.
StabilityCase make(std::string name, std::string measure, double worst, double tolerance);

// A directional light of the library's spectrum `name` at irradiance e.
Light light_of(const platform::SpectralLibrary& lib, const char* name, spectral::Vec3 dir,
               double e = 1);

// The cases of stability_range.cpp: irradiance from 1e-6 to 1e10, in float and every fixed
// tier, baked and sampled.
void range_cases(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out);

// The cases of stability_dome.cpp: a dome light's sharpest lobe, grazing views and horizons, in
// the float modes.
void dome_cases(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out);

}  // namespace spectrast::verify::stability_support
