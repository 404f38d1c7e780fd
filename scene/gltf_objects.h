// A glTF file taken whole by a scene's object entry ({"gltf": FILE, "materials": {...}}): one
// object per glTF material it draws, each with the material its metallic-roughness parameters
// give (gltf_materials.h; identical parameters share one) or the scene's material named for it in
// "materials". The file's notes join the scene's.
#pragma once

#include <functional>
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
std::vector<Object> gltf_objects(const Json& j, const std::string& path,
                                 const GltfObjectContext& context);

}  // namespace spectrast::scene
