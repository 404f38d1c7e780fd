// Wavefront OBJ meshes (tinyobjloader), indexed: each distinct (position, normal, texture
// coordinate) of the file's face corners is one vertex, so a mesh is transformed once per vertex,
// not once per face around it. Corners without a usable normal in the file take
// geometry/crease_normals.h's. With their MTL materials (load_obj_parts): one mesh per usemtl
// material.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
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
  int32_t normal;    // the file's normal index, or -1: none given, or not a direction
  int32_t texcoord;  // the file's vt index, or -1
};

// The file's faces as one mesh; face_material (when given) takes each triangle's material id.
geometry::Mesh build_mesh(const tinyobj::ObjReader& reader, const std::string& file,
                          const std::string& json_path, const JsonReader& r,
                          std::vector<int>* face_material) {
  const tinyobj::attrib_t& a = reader.GetAttrib();
  const size_t position_count = a.vertices.size() / 3, normal_count = a.normals.size() / 3;
  const size_t texcoord_count = a.texcoords.size() / 2;
  std::vector<Corner> corners;
  std::vector<glm::vec3> file_normals(normal_count);  // zero where not a direction
  for (size_t n = 0; n < normal_count; ++n) file_normals[n] = unit_normal(&a.normals[3 * n]);
  bool every_corner_has_a_normal = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    if (face_material != nullptr) {
      for (size_t f = 0; f < shape.mesh.indices.size() / 3; ++f)
        face_material->push_back(f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f]
                                                                    : -1);
    }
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
      if (idx.texcoord_index >= 0 && size_t(idx.texcoord_index) >= texcoord_count) {
        r.fail(json_path, file + ": a face refers to texture coordinate " +
                              std::to_string(int64_t{idx.texcoord_index} + 1) +
                              ", which does not exist (the file has " +
                              std::to_string(texcoord_count) + ")");
      }
      const bool has =
          idx.normal_index >= 0 && file_normals[size_t(idx.normal_index)] != glm::vec3(0);
      every_corner_has_a_normal = every_corner_has_a_normal && has;
      corners.push_back(
          {uint32_t(idx.vertex_index), has ? idx.normal_index : -1, idx.texcoord_index});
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

  // One vertex per (position, file normal, vt) and per (position, computed normal's bits, vt):
  // corners whose crease sums took the same faces have the same bits and share a vertex. A file
  // with vt lines gives every vertex texture coordinates ((0, 0) where a corner has none), with
  // v turned to glTF's convention (OBJ's v = 0 is the image's bottom row).
  geometry::Mesh m;
  m.indices.reserve(corners.size());
  const bool textured = texcoord_count > 0;
  std::map<std::tuple<uint32_t, int32_t, int32_t>, uint32_t> file_vertex;
  std::map<std::tuple<uint32_t, uint32_t, uint32_t, uint32_t, int32_t>, uint32_t> computed_vertex;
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
          file_vertex.try_emplace(std::make_tuple(c.position, c.normal, c.texcoord), next);
      added = inserted, index = at->second;
    } else {
      normal = computed[k];
      const auto [at, inserted] = computed_vertex.try_emplace(
          std::make_tuple(c.position, bits(normal.x), bits(normal.y), bits(normal.z), c.texcoord),
          next);
      added = inserted, index = at->second;
    }
    if (added) {
      m.positions.push_back(positions[c.position]);
      m.normals.push_back(normal);
      if (textured) {
        const float* t = c.texcoord >= 0 ? &a.texcoords[2 * size_t(c.texcoord)] : nullptr;
        m.uvs.push_back(t != nullptr ? glm::vec2(t[0], 1 - t[1]) : glm::vec2(0));
      }
    }
    m.indices.push_back(index);
  }
  return m;
}

// The triangles of m whose face_material is `material`, with only the vertices they use.
geometry::Mesh part_of(const geometry::Mesh& m, const std::vector<int>& face_material,
                       int material) {
  geometry::Mesh part;
  std::unordered_map<uint32_t, uint32_t> vertex;
  for (size_t t = 0; t < face_material.size(); ++t) {
    if (face_material[t] != material) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = m.indices[3 * t + size_t(k)];
      const auto [at, added] = vertex.try_emplace(i, uint32_t(part.positions.size()));
      if (added) {
        part.positions.push_back(m.positions[i]);
        part.normals.push_back(m.normals[i]);
        if (!m.uvs.empty()) part.uvs.push_back(m.uvs[i]);
      }
      part.indices.push_back(at->second);
    }
  }
  return part;
}

}  // namespace

geometry::Mesh load_obj_text(const std::string& text, const std::string& file,
                             const std::string& json_path, const JsonReader& r) {
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (!reader.ParseFromString(text, "", config)) {
    r.fail(json_path,
           "cannot read OBJ file " + file + (reader.Error().empty() ? "" : ": " + reader.Error()));
  }
  return build_mesh(reader, file, json_path, r, nullptr);
}

ObjFile load_obj_parts(const std::string& file, const std::string& json_path, const JsonReader& r) {
  const std::string text = read_mesh_file(file, "OBJ", json_path, r);
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  const size_t slash = file.find_last_of('/');
  config.mtl_search_path = slash == std::string::npos ? "./" : file.substr(0, slash + 1);
  // The MTL is read by its own reader (the mtllib line names it, beside the file), so a missing
  // one is reported here, not skipped as ParseFromString would skip it.
  std::string mtl_name;
  {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("mtllib", 0) == 0) {
        const size_t at = line.find_first_not_of(" \t", 6);
        if (at != std::string::npos) mtl_name = line.substr(at);
        while (!mtl_name.empty() && (mtl_name.back() == '\r' || mtl_name.back() == ' '))
          mtl_name.pop_back();
        break;
      }
    }
  }
  std::string mtl_text;
  if (!mtl_name.empty()) {
    mtl_text = read_mesh_file(config.mtl_search_path + mtl_name, "MTL", json_path, r);
  }
  if (!reader.ParseFromString(text, mtl_text, config)) {
    r.fail(json_path,
           "cannot read OBJ file " + file + (reader.Error().empty() ? "" : ": " + reader.Error()));
  }
  std::vector<int> face_material;
  const geometry::Mesh all = build_mesh(reader, file, json_path, r, &face_material);
  ObjFile out;
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    ObjMaterial o;
    o.name = m.name;
    for (int c = 0; c < 3; ++c) o.kd[c] = m.diffuse[c], o.ks[c] = m.specular[c];
    o.ns = m.shininess;
    o.diffuse_texture = m.diffuse_texname;
    out.materials.push_back(o);
  }
  std::vector<int> order;
  for (const int id : face_material) {
    if (id >= int(out.materials.size())) {
      r.fail(json_path, file + ": a face uses material " + std::to_string(id) +
                            ", which its MTL does not define");
    }
    if (std::find(order.begin(), order.end(), id) == order.end()) order.push_back(id);
  }
  for (const int id : order) out.parts.push_back({id, part_of(all, face_material, id)});
  return out;
}

geometry::Mesh load_obj(const std::string& file, const std::string& json_path,
                        const JsonReader& r) {
  return load_obj_text(read_mesh_file(file, "OBJ", json_path, r), file, json_path, r);
}

}  // namespace spectrast::scene
