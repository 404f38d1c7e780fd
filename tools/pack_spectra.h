// The asset pack's optional spectra (asset_format.h's SpectraRecord): what the device needs to
// bake the scene's materials against a light spectrum of its own (runtime/spectrum_bake.h).
#pragma once

#include <cstdint>

#include "scene/renderer.h"
#include "tools/pack_writer.h"

namespace spectrast::tools {

// Appends the spectra of scene `s` as renderer `r` (baked, the microcontroller tier) baked it:
// its spectral samples with their luminance and display weights, each light's irradiance, each
// material's k_d, k_s and Fresnel table over the samples. The SpectraRecord's offset.
uint32_t append_spectra(const scene::Scene& s, const scene::Renderer& r, PackWriter& w);

}  // namespace spectrast::tools
