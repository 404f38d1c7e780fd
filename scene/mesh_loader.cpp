#include "scene/mesh_loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include "scene/gltf_loader.h"

namespace spectrast::scene {
namespace {

// Appends a triangle with its own (flat) normal.
void flat_triangle(geometry::Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  n = len > 0 ? n / len : glm::vec3(0, 0, 1);
  const uint32_t base = uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), {a, b, c});
  m.normals.insert(m.normals.end(), {n, n, n});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

// Two triangles, a b c and a c d, textured as an image whose bottom-left corner is at a, bottom
// right at b and top-right at c.
void quad(geometry::Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  flat_triangle(m, a, b, c);
  flat_triangle(m, a, c, d);
  m.uvs.insert(m.uvs.end(), {{0, 1}, {1, 1}, {1, 0}, {0, 1}, {1, 0}, {0, 0}});
}

}  // namespace

std::string read_mesh_file(const std::string& file, const char* kind, const std::string& json_path,
                           const JsonReader& r) {
  std::error_code ec;
  const std::string cannot = std::string("cannot read ") + kind + " file " + file;
  if (!std::filesystem::is_regular_file(file, ec))
    r.fail(json_path, cannot + ": not a regular file");
  if (std::filesystem::file_size(file, ec) > (1u << 30))
    r.fail(json_path, file + ": larger than 1 GiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) r.fail(json_path, cannot + ": no such file or no permission");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

geometry::Mesh load_mesh(const JsonReader& r, const Json& j, const std::string& p,
                         const SpectrumParser& files, std::vector<std::string>* notes) {
  r.expect_object(j, p);
  if (j.size() != 1)
    r.fail(p, "expected exactly one of: sphere, torus, plane, box, triangles, obj");
  const std::string kind = j.begin().key();
  const Json& v = j.begin().value();
  const std::string q = child(p, kind);
  if (kind == "sphere") {
    r.expect_keys(v, q, {"radius", "segments"});
    const double radius =
        v.contains("radius") ? r.number_in(v["radius"], child(q, "radius"), 1e-6, 1e6) : 1.0;
    const int64_t seg =
        v.contains("segments") ? r.integer_in(v["segments"], child(q, "segments"), 4, 4096) : 32;
    return geometry::uv_sphere(float(radius), uint32_t(seg),
                               uint32_t(std::max<int64_t>(2, seg / 2)));
  }
  if (kind == "torus") {
    r.expect_keys(v, q, {"major_radius", "minor_radius", "segments", "sides"});
    const double big = v.contains("major_radius")
                           ? r.number_in(v["major_radius"], child(q, "major_radius"), 1e-6, 1e6)
                           : 1.0;
    const double small = v.contains("minor_radius")
                             ? r.number_in(v["minor_radius"], child(q, "minor_radius"), 1e-6, 1e6)
                             : 0.3;
    const int64_t seg =
        v.contains("segments") ? r.integer_in(v["segments"], child(q, "segments"), 3, 4096) : 48;
    const int64_t sides =
        v.contains("sides") ? r.integer_in(v["sides"], child(q, "sides"), 3, 4096) : 24;
    return geometry::torus(float(big), float(small), uint32_t(seg), uint32_t(sides));
  }
  geometry::Mesh m;
  if (kind == "plane") {  // in the xy plane, facing +z
    r.expect_keys(v, q, {"size"});
    float w = 1, h = 1;
    if (v.contains("size")) {
      if (!v["size"].is_array() || v["size"].size() != 2)
        r.fail(child(q, "size"), "expected [width, height]");
      w = float(r.number_in(v["size"][0], child(child(q, "size"), size_t{0}), 1e-9, 1e9));
      h = float(r.number_in(v["size"][1], child(child(q, "size"), 1), 1e-9, 1e9));
    }
    quad(m, {-w / 2, -h / 2, 0}, {w / 2, -h / 2, 0}, {w / 2, h / 2, 0}, {-w / 2, h / 2, 0});
    return m;
  }
  if (kind == "box") {  // centred, faces outward
    r.expect_keys(v, q, {"size"});
    const glm::vec3 s = v.contains("size") ? r.vec3(v["size"], child(q, "size")) : glm::vec3(1);
    const glm::vec3 h = s * 0.5f;
    const glm::vec3 c[8] = {{-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z},
                            {-h.x, h.y, -h.z},  {-h.x, -h.y, h.z}, {h.x, -h.y, h.z},
                            {h.x, h.y, h.z},    {-h.x, h.y, h.z}};
    quad(m, c[4], c[5], c[6], c[7]);  // +z
    quad(m, c[1], c[0], c[3], c[2]);  // -z
    quad(m, c[5], c[1], c[2], c[6]);  // +x
    quad(m, c[0], c[4], c[7], c[3]);  // -x
    quad(m, c[7], c[6], c[2], c[3]);  // +y
    quad(m, c[0], c[1], c[5], c[4]);  // -y
    return m;
  }
  if (kind == "triangles") {
    if (!v.is_array() || v.empty() || v.size() % 3 != 0) {
      r.fail(q, "expected an array of vertices [x, y, z], three per triangle");
    }
    for (size_t i = 0; i < v.size(); i += 3) {
      flat_triangle(m, r.vec3(v[i], child(q, i)), r.vec3(v[i + 1], child(q, i + 1)),
                    r.vec3(v[i + 2], child(q, i + 2)));
    }
    return m;
  }
  if (kind == "obj") {
    const std::string file = files.resolve(r.string(v, q));
    return load_obj(file, q, r);
  }
  if (kind == "gltf") {
    const std::string file = files.resolve(r.string(v, q));
    GltfMesh g = load_gltf(file, q, r);
    notes->insert(notes->end(), g.notes.begin(), g.notes.end());
    note_untaken(g, file, false, false, notes);
    return std::move(g.mesh);
  }
  r.fail(q, "unknown mesh \"" + kind +
                "\"; expected one of: sphere, torus, plane, box, triangles, obj, gltf");
}

}  // namespace spectrast::scene
