// Wavefront OBJ meshes (tinyobjloader), indexed: each distinct (position, normal) pair of the
// file's face corners is one vertex, so a mesh is transformed once per vertex, not once per face
// around it. Corners without a usable normal in the file take geometry/crease_normals.h's.
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>
#include "geometry/crease_normals.h"
#include "scene/mesh_loader.h"

namespace spectrast::scene {
namespace {

// A file normal as a unit vector, normalised in double (a float's square sum under- or
// overflows for components near 1e-20 or 1e20); the zero vector when it is not a direction:
// zero, or not finite.
glm::vec3 unit_normal(const float* n) {
  const glm::dvec3 d(n[0], n[1], n[2]);
  const double length = glm::length(d);
  return length > 0 && std::isfinite(length) ? glm::vec3(d / length) : glm::vec3(0);
}

struct Corner {
  uint32_t position;
  int32_t normal;  // the file's normal index, or -1: none given, or not a direction
};

}  // namespace

geometry::Mesh load_obj(const std::string& file, const std::string& json_path,
                        const JsonReader& r) {
  return load_obj_text(read_mesh_file(file, "OBJ", json_path, r), file, json_path, r);
}

geometry::Mesh load_obj_text(const std::string& text, const std::string& file,
                             const std::string& json_path, const JsonReader& r) {
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (!reader.ParseFromString(text, "", config)) {
    r.fail(json_path,
           "cannot read OBJ file " + file + (reader.Error().empty() ? "" : ": " + reader.Error()));
  }
  const tinyobj::attrib_t& a = reader.GetAttrib();
  const size_t position_count = a.vertices.size() / 3, normal_count = a.normals.size() / 3;
  std::vector<Corner> corners;
  std::vector<glm::vec3> file_normals(normal_count);  // zero where not a direction
  for (size_t n = 0; n < normal_count; ++n) file_normals[n] = unit_normal(&a.normals[3 * n]);
  bool every_corner_has_a_normal = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& idx : shape.mesh.indices) {
      // Indices compared as size_t: a face may name vertex 2^31 - 1 (found by fuzzing).
      if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= position_count) {
        r.fail(json_path,
               file + ": a face refers to vertex " + std::to_string(int64_t{idx.vertex_index} + 1) +
                   ", which does not exist (the file has " + std::to_string(position_count) + ")");
      }
      if (idx.normal_index >= 0 && size_t(idx.normal_index) >= normal_count) {
        r.fail(json_path,
               file + ": a face refers to normal " + std::to_string(int64_t{idx.normal_index} + 1) +
                   ", which does not exist (the file has " + std::to_string(normal_count) + ")");
      }
      const bool has =
          idx.normal_index >= 0 && file_normals[size_t(idx.normal_index)] != glm::vec3(0);
      every_corner_has_a_normal = every_corner_has_a_normal && has;
      corners.push_back({uint32_t(idx.vertex_index), has ? idx.normal_index : -1});
    }
  }
  if (corners.empty()) r.fail(json_path, file + ": no faces");

  std::vector<glm::vec3> positions(position_count);
  for (size_t v = 0; v < position_count; ++v)
    positions[v] = {a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]};
  std::vector<glm::vec3> computed;
  if (!every_corner_has_a_normal) {
    std::vector<uint32_t> corner_position(corners.size());
    for (size_t k = 0; k < corners.size(); ++k) corner_position[k] = corners[k].position;
    computed = geometry::crease_normals(positions, corner_position);
  }

  // One vertex per (position, file normal) and per (position, computed normal's bits): corners
  // whose crease sums took the same faces have the same bits and share a vertex.
  geometry::Mesh m;
  m.indices.reserve(corners.size());
  std::unordered_map<uint64_t, uint32_t> file_vertex;
  std::map<std::tuple<uint32_t, uint32_t, uint32_t, uint32_t>, uint32_t> computed_vertex;
  const auto bits = [](float f) {
    uint32_t u;
    static_assert(sizeof u == sizeof f);
    __builtin_memcpy(&u, &f, sizeof u);
    return u;
  };
  for (size_t k = 0; k < corners.size(); ++k) {
    const Corner& c = corners[k];
    const uint32_t next = uint32_t(m.positions.size());
    glm::vec3 normal;
    bool added;
    uint32_t index;
    if (c.normal >= 0) {
      normal = file_normals[size_t(c.normal)];
      const auto [at, inserted] =
          file_vertex.try_emplace(uint64_t(c.position) << 32 | uint32_t(c.normal), next);
      added = inserted, index = at->second;
    } else {
      normal = computed[k];
      const auto [at, inserted] = computed_vertex.try_emplace(
          std::make_tuple(c.position, bits(normal.x), bits(normal.y), bits(normal.z)), next);
      added = inserted, index = at->second;
    }
    if (added) {
      m.positions.push_back(positions[c.position]);
      m.normals.push_back(normal);
    }
    m.indices.push_back(index);
  }
  return m;
}

}  // namespace spectrast::scene
