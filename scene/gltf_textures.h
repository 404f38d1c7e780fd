// A glTF material's texture as bytes and a sampler (glTF 2.0 sections 3.8.2 to 3.8.4), every
// index and byte range checked: the texture's source image, which is a buffer view's bytes, a
// data URI (decoded by tinygltf, handed over in `data_uri_images`) or a file beside the glTF file
// (refused where the loader may not read files: the fuzz target's entry).
#pragma once

#include <map>
#include <string>

#include "scene/gltf_loader.h"

namespace tinygltf {
class Model;
}

namespace spectrast::scene {

struct GltfPlace {
  const std::string& file;       // the glTF file, for messages and its folder
  const std::string& json_path;  // the scene's place of the mesh
  const JsonReader& r;
  bool files;  // external images may be read
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    r.fail(json_path, file + ": " + where + ": " + what);
  }
};

// Texture `index` of the material at glTF path `where` (its ".pbrMetallicRoughness
// .baseColorTexture"), for TEXCOORD_`texcoord`.
GltfTexture gltf_texture(const tinygltf::Model& m, int index, int texcoord,
                         const std::string& where,
                         const std::map<int, std::string>& data_uri_images, const GltfPlace& at);

}  // namespace spectrast::scene
