// Builds an asset pack (runtime/asset_format.h) from a scene on the host: each object's mesh in
// vertex-cache order and in meshlets (meshoptimizer) with their back-face cones and spheres, the
// scene's materials baked for each of its lights in the fixed-point microcontroller tier (the
// host renderer's frame plan), their cos^n tables, and the display packer's tables.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace spectrast::tools {

// Throws scene::SceneError (naming the scene file) for what a pack cannot hold: an object
// beyond +-16384 units, more than 8 lights, a screen-space camera.
std::vector<uint8_t> build_pack(const scene::Scene& scene);

// The pack as C++: `alignas(8) extern const uint8_t NAME[] = {...};` and its size, so firmware
// links it into flash and opens it in place.
std::string pack_as_cpp(const std::vector<uint8_t>& pack, const std::string& name,
                        const std::string& source);

}  // namespace spectrast::tools
