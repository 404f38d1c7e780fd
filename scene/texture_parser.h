// A scene file's texture of reflectance, in place of a k_d spectrum:
//   "kd": {"texture": "wood.png", "factor": [r, g, b], "wrap": "repeat"}
// a PNG or JPEG file (sRGB, relative to the scene's folder), a linear factor per channel in
// [0, 1] (default 1), and how coordinates outside [0, 1] wrap: "repeat" (the default), "clamp" or
// "mirror". Filtered trilinearly (kd_texture.h, spectral/texture.h).
#pragma once

#include "scene/spectrum_parser.h"
#include "spectral/texture_kd.h"

namespace spectrast::scene {

bool is_texture(const Json& j);

// The texture of entry j at JSON path p; *max_factor takes the factor's largest channel (the
// largest k_d the texture can reach, for the energy check).
const spectral::SpectralTexture* parse_kd_texture(const JsonReader& r, const Json& j,
                                                  const std::string& p,
                                                  const SpectrumParser& spectra, Scene& scene,
                                                  double* max_factor);

}  // namespace spectrast::scene
