// libFuzzer target: the OBJ loader (tinyobjloader and our checks) on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/mesh_loader.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const spectrast::scene::JsonReader reader("fuzz.json");
  try {
    const auto mesh =
        spectrast::scene::load_obj_text(std::string(reinterpret_cast<const char*>(data), size),
                                        "fuzz.obj", "/objects/0/mesh/obj", reader);
    // Every index refers to a vertex; every normal is a unit vector (the file's normalised, or
    // the crease rule's).
    for (uint32_t i : mesh.indices) {
      if (i >= mesh.positions.size()) __builtin_trap();
    }
    if (mesh.normals.size() != mesh.positions.size()) __builtin_trap();
    for (const glm::vec3& n : mesh.normals) {
      const float length2 = n.x * n.x + n.y * n.y + n.z * n.z;
      if (!(length2 > 0.999f && length2 < 1.001f)) __builtin_trap();
    }
  } catch (const spectrast::scene::SceneError&) {
  }
  return 0;
}
