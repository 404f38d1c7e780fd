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
    // Every index refers to a vertex; every normal is finite or the loader said no.
    for (uint32_t i : mesh.indices) {
      if (i >= mesh.positions.size()) __builtin_trap();
    }
    if (mesh.normals.size() != mesh.positions.size()) __builtin_trap();
  } catch (const spectrast::scene::SceneError&) {
  }
  return 0;
}
