// libFuzzer target: the glTF loader (tinygltf and our checks) on arbitrary bytes, .gltf text or
// .glb binary, without file system access.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const spectrast::scene::JsonReader reader("fuzz.json");
  try {
    const auto g =
        spectrast::scene::load_gltf_bytes(std::string(reinterpret_cast<const char*>(data), size),
                                          "fuzz.gltf", "/objects/0/mesh/gltf", reader);
    // Every index refers to a vertex, three a triangle; one unit normal a vertex.
    const auto& m = g.mesh;
    if (m.indices.size() % 3 != 0 || m.normals.size() != m.positions.size()) __builtin_trap();
    for (uint32_t i : m.indices)
      if (i >= m.positions.size()) __builtin_trap();
    for (const auto& n : m.normals) {
      const float len2 = n.x * n.x + n.y * n.y + n.z * n.z;
      if (!(len2 > 0.99f && len2 < 1.01f)) __builtin_trap();
    }
  } catch (const spectrast::scene::SceneError&) {
  }
  return 0;
}
