// A scene file's light entries (docs/scene-format.md): directional, point and spot lights as
// they are; a hemisphere light as a sky dome and an optional ground dome, an ambient light as two
// domes of one spectrum (spectral/dome.h), each dome one of the scene's at most 8 lights.
#pragma once

#include <string>
#include <vector>

#include "scene/json_reader.h"
#include "scene/spectrum_parser.h"
#include "spectral/material.h"

namespace spectrast::scene {

// Appends the lights of the entry j at JSON pointer p to out; bad input throws SceneError naming
// the place.
void parse_light(const JsonReader& r, const SpectrumParser& spectra, const Json& j,
                 const std::string& p, std::vector<spectral::Light>* out);

}  // namespace spectrast::scene
