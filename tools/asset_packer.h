// Builds an asset pack (runtime/asset_format.h) from a scene on the host: each object's mesh in
// vertex-cache order and in meshlets (meshoptimizer) with their back-face cones and spheres, the
// scene's materials baked for each of its lights in the fixed-point microcontroller tier (the
// host renderer's frame plan), their cos^n tables, and the display packer's tables.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/asset_format.h"
#include "scene/scene.h"

namespace spectrast::tools {

struct PackOptions {
  // The spectra a device needs to re-bake the materials against a light spectrum of its own
  // (asset_format.h's SpectraRecord, runtime/spectrum_bake.h): 4 bytes a sample for each
  // material's k_d and k_s, 128 times that for a Fresnel table.
  bool spectra = false;
};

// Throws scene::SceneError (naming the scene file) for what a pack cannot hold: an object
// beyond +-16384 units, more than 8 lights, a screen-space camera.
std::vector<uint8_t> build_pack(const scene::Scene& scene, const PackOptions& options = {});

// The display packer's tables: the 16-bit sRGB code of linear i / 4096, and that code quantised
// to 5 and 6 bits for RGB565 as q << 5 | k, q the undithered value and k how many of the 16
// Bayer values platform::quantize_channel rounds up at (the threshold grows with the Bayer
// value: exactly those below k).
runtime::DisplayTables make_display_tables();

// The pack as C++: `alignas(8) extern const uint8_t NAME[] = {...};` and its size, so firmware
// links it into flash and opens it in place.
std::string pack_as_cpp(const std::vector<uint8_t>& pack, const std::string& name,
                        const std::string& source);

}  // namespace spectrast::tools
