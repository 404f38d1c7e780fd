// A glTF file taken whole by a scene's object entry ({"gltf": FILE, "materials": {...}}): one
// object per glTF material it draws, each with the material its metallic-roughness parameters
// give (gltf_materials.h; identical parameters share one) or the scene's material named for it in
// "materials". With "camera": true the scene's camera is the file's first perspective camera;
// with "lights": true its KHR_lights_punctual lights join the scene's, by these rules:
//   - the colour (linear sRGB) becomes the spectrum as a light colour (spectrum_parser.h: white
//     is D65) and the intensity the light's irradiance, 1 lux (directional) or 1 candela (point,
//     1 lux at 1 m) to 1, the scene format's white surface lit head-on at Y = 1;
//   - a spot light is not taken, nor a point light's range (1/r^2 everywhere): each noted.
// The entry's transform (`placement`) places the camera and lights as it places the objects. The
// file's notes join the scene's.
#pragma once

#include <functional>
#include <glm/mat4x4.hpp>
#include <vector>

#include "scene/scene.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

struct GltfObjectContext {
  const JsonReader& reader;
  const platform::SpectralLibrary& lib;
  const SpectrumParser& spectra;
  Scene& scene;  // takes the materials made and the notes
  // The scene's material of a name (the entry's "materials" values), or an error.
  std::function<uint32_t(const Json& name, const std::string& path)> material_index;
};

// The objects in the file's space: the caller places them (the entry's transform and spin).
std::vector<Object> gltf_objects(const Json& j, const std::string& path, const glm::mat4& placement,
                                 const GltfObjectContext& context);

}  // namespace spectrast::scene
