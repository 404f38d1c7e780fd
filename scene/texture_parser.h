// A scene file's texture of reflectance, in place of a k_d spectrum:
//   "kd": {"texture": "wood.png", "factor": [r, g, b], "wrap": "repeat"}
// a PNG or JPEG file (sRGB, relative to the scene's folder), a linear factor per channel in
// [0, 1] (default 1), and how coordinates outside [0, 1] wrap: "repeat" (the default), "clamp" or
// "mirror". Filtered trilinearly (kd_texture.h, spectral/texture.h).
#pragma once

#include "scene/kd_texture.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

bool is_texture(const Json& j);

// The texture of entry j at JSON path p, kept in scene.textures (the last of them).
const KdTexture& parse_kd_texture(const JsonReader& r, const Json& j, const std::string& p,
                                  const SpectrumParser& spectra, Scene& scene);

}  // namespace spectrast::scene
