// Stiff and extreme cases, each measured against its reference with a stated tolerance, in float
// and in fixed point: shininess from 1 to 1e6, grazing light and view, L = -V, the exact mirror
// direction, zero-length normals, Fresnel at 0 and 90 degrees, spiky and extreme spectra,
// irradiance from 1e-6 to 1e9, and geometry that breaks naive rasterizers.
#pragma once

#include <string>
#include <vector>

#include "platform/spectral_data.h"

namespace spectrast::verify {

struct StabilityCase {
  std::string name;
  std::string measure;  // what `worst` is
  double worst = 0;
  double tolerance = 0;
  bool holds = false;
};

std::vector<StabilityCase> run_stability(const platform::SpectralLibrary& lib);

std::string stability_table(const std::vector<StabilityCase>& cases);

}  // namespace spectrast::verify
