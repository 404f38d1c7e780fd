// Reading a glTF model's accessors (glTF 2.0 section 3.6) with every index and byte range
// checked against its buffer view and buffer, and a primitive's corners as triangles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/json_reader.h"

namespace tinygltf {
class Model;
}

namespace spectrast::scene {

// "array[i]", a glTF JSON path's step.
inline std::string gltf_at(const char* array, size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

inline constexpr size_t kGltfMaxVertices = size_t{1} << 26;  // a mesh's, over its primitives
inline constexpr int kGltfTriangles = 4, kGltfTriangleStrip = 5, kGltfTriangleFan = 6;

class GltfAccessors {
 public:
  // Errors name `file` and the glTF path under the scene's `json_path`.
  GltfAccessors(const tinygltf::Model& m, const std::string& file, const std::string& json_path,
                const JsonReader& r)
      : m_(m), file_(file), json_path_(json_path), r_(r) {}

  // Float VEC3 elements of accessor `index`; with `finite`, each one checked to be finite.
  std::vector<glm::dvec3> vec3s(int index, const std::string& where, bool finite) const;
  // VEC2 texture coordinates of accessor `index` (glTF 2.0 section 3.7.2.1: float, or unsigned
  // byte or short normalised), each checked to be finite.
  std::vector<glm::dvec2> texcoords(int index, const std::string& where) const;
  // Unsigned scalar indices of accessor `index`, each below `vertices`.
  std::vector<uint32_t> indices(int index, size_t vertices, const std::string& where) const;

 private:
  struct View {
    const uint8_t* base;
    size_t stride, count;
    int component;
  };
  View view(int index, int type, const std::string& where) const;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    r_.fail(json_path_, file_ + ": " + where + ": " + what);
  }

  const tinygltf::Model& m_;
  const std::string& file_;
  const std::string& json_path_;
  const JsonReader& r_;
};

// A primitive's corners (mode 4, 5 or 6) as triangles: strips and fans unrolled, fronts kept
// counter-clockwise.
std::vector<uint32_t> triangle_corners(int mode, const std::vector<uint32_t>& corners);

}  // namespace spectrast::scene
