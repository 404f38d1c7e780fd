#include "scene/gltf_loader.h"

#include "scene/gltf_accessors.h"
#include "scene/gltf_textures.h"
#include "scene/mesh_loader.h"
#include "scene/tinygltf_config.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace spectrast::scene {
namespace {

// The extensions whose absence changes nothing a mesh draws (KHR_lights_punctual and the
// material extensions are named in a note; the object's material replaces the file's).
bool mesh_ignores(const std::string& extension) {
  return extension == "KHR_lights_punctual" || extension.rfind("KHR_materials_", 0) == 0 ||
         extension == "KHR_texture_transform";
}

class Builder {
 public:
  Builder(const tinygltf::Model& m, const std::map<int, std::string>& data_uri_images,
          const GltfPlace& at)
      : m_(m),
        file_(at.file),
        json_path_(at.json_path),
        r_(at.r),
        at_(at),
        data_uri_images_(data_uri_images),
        acc_(m, at.file, at.json_path, at.r) {}

  GltfMesh build() {
    for (const std::string& e : m_.extensionsRequired) {
      if (!mesh_ignores(e))
        fail("extensionsRequired", "requires " + e + ", which is not supported");
    }
    note_unsupported();
    read_materials();
    for (const int root : roots()) visit(root, glm::dmat4(1.0), 0);
    for (const GltfPart& part : out_.parts) geometry::append(out_.mesh, part.mesh);
    if (out_.mesh.indices.empty()) fail("scenes", "no triangles to draw");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    r_.fail(json_path_, file_ + ": " + where + ": " + what);
  }

  void note(const std::string& what) { out_.notes.push_back(file_ + ": " + what); }

  void note_unsupported() {
    if (!m_.skins.empty())
      note("skins (" + std::to_string(m_.skins.size()) + "): the meshes are drawn in bind pose");
    if (!m_.animations.empty())
      note("animations (" + std::to_string(m_.animations.size()) + "): not played");
    for (const std::string& e : m_.extensionsUsed)
      if (e != "KHR_lights_punctual") note("extension " + e + ": not used");
  }

  void read_materials() {
    for (size_t i = 0; i < m_.materials.size(); ++i) {
      const tinygltf::Material& t = m_.materials[i];
      GltfMaterial g;
      g.name = t.name.empty() ? "material " + std::to_string(i) : t.name;
      const auto& pbr = t.pbrMetallicRoughness;
      for (size_t k = 0; k < 4 && k < pbr.baseColorFactor.size(); ++k) {
        g.base_color[k] = pbr.baseColorFactor[k];
        if (!(g.base_color[k] >= 0 && g.base_color[k] <= 1))
          fail(gltf_at("materials", i) + ".pbrMetallicRoughness.baseColorFactor",
               "expected [0, 1]");
      }
      g.metallic = pbr.metallicFactor, g.roughness = pbr.roughnessFactor;
      if (!(g.metallic >= 0 && g.metallic <= 1) || !(g.roughness >= 0 && g.roughness <= 1))
        fail(gltf_at("materials", i) + ".pbrMetallicRoughness", "factors must lie in [0, 1]");
      g.double_sided = t.doubleSided;
      g.alpha_mode = t.alphaMode.empty() ? "OPAQUE" : t.alphaMode;
      g.alpha_cutoff = t.alphaCutoff;
      g.base_color_texture = pbr.baseColorTexture.index >= 0;
      if (g.base_color_texture) {
        g.base_texture =
            gltf_texture(m_, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                         gltf_at("materials", i) + ".pbrMetallicRoughness.baseColorTexture",
                         data_uri_images_, at_);
      }
      if (t.extras.IsObject() && t.extras.Has("spectrast_metal") &&
          t.extras.Get("spectrast_metal").IsString()) {
        g.metal = t.extras.Get("spectrast_metal").Get<std::string>();
      }
      out_.materials.push_back(g);
    }
  }

  geometry::Mesh& part_of(int material, const std::string& where) {
    if (material >= int(m_.materials.size())) fail(where + ".material", "no such material");
    for (GltfPart& p : out_.parts)
      if (p.material == material) return p.mesh;
    out_.parts.push_back({material < 0 ? -1 : material, {}});
    return out_.parts.back().mesh;
  }

  // The nodes the file's scene draws: its default scene's, else its first scene's, else every
  // node that is no other's child.
  std::vector<int> roots() const {
    const int n = int(m_.nodes.size());
    std::vector<int> out;
    if (!m_.scenes.empty()) {
      const int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
      if (s >= int(m_.scenes.size())) fail("scene", "no scene " + std::to_string(s));
      const auto& nodes = m_.scenes[size_t(s)].nodes;
      for (size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i] < 0 || nodes[i] >= n)
          fail(gltf_at("scenes", size_t(s)) + ".nodes[" + std::to_string(i) + "]", "no such node");
        out.push_back(nodes[i]);
      }
      return out;
    }
    std::vector<bool> child(size_t(n), false);
    for (const tinygltf::Node& node : m_.nodes)
      for (const int c : node.children)
        if (c >= 0 && c < n) child[size_t(c)] = true;
    for (int i = 0; i < n; ++i)
      if (!child[size_t(i)]) out.push_back(i);
    return out;
  }

  glm::dmat4 local(const tinygltf::Node& node, const std::string& where) const {
    glm::dmat4 t(1.0);
    if (node.matrix.size() == 16) {
      t = glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
    } else {
      if (!node.matrix.empty()) fail(where + ".matrix", "expected 16 numbers");
      glm::dvec3 tr(0.0), sc(1.0);
      glm::dquat q(1.0, 0.0, 0.0, 0.0);
      if (node.translation.size() == 3) tr = glm::make_vec3(node.translation.data());
      if (node.scale.size() == 3) sc = glm::make_vec3(node.scale.data());
      if (node.rotation.size() == 4) {
        const auto& r = node.rotation;  // x, y, z, w
        q = glm::dquat(r[3], r[0], r[1], r[2]);
        const double len = glm::length(q);
        if (!(len > 0.5 && len < 1.5)) fail(where + ".rotation", "expected a unit quaternion");
        q /= len;
      }
      t = glm::translate(glm::dmat4(1.0), tr) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), sc);
    }
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(t[c][r])) fail(where, "its transform is not finite");
    return t;
  }

  void visit(int index, const glm::dmat4& parent, int depth) {
    const std::string where = gltf_at("nodes", size_t(index));
    if (index < 0 || index >= int(m_.nodes.size())) fail(where, "no such node");
    if (depth > int(m_.nodes.size()) || on_path_.count(index))
      fail(where, "a cycle: the node is its own ancestor");
    on_path_.insert(index);
    const tinygltf::Node& node = m_.nodes[size_t(index)];
    const glm::dmat4 world = parent * local(node, where);
    if (node.mesh >= 0) {
      if (node.mesh >= int(m_.meshes.size())) fail(where + ".mesh", "no such mesh");
      add_mesh(size_t(node.mesh), world);
    }
    if (node.camera >= 0) add_camera(node, where, world);
    const auto light = node.extensions.find("KHR_lights_punctual");
    if (light != node.extensions.end() && light->second.Has("light"))
      add_light(light->second.Get("light").GetNumberAsInt(), where, world);
    for (const int c : node.children) visit(c, world, depth + 1);
    on_path_.erase(index);
  }

  static glm::dvec3 direction(const glm::dmat4& world, const glm::dvec3& local) {
    return glm::normalize(glm::dvec3(world * glm::dvec4(local, 0.0)));
  }

  void add_camera(const tinygltf::Node& node, const std::string& where, const glm::dmat4& world) {
    if (node.camera >= int(m_.cameras.size())) fail(where + ".camera", "no such camera");
    const tinygltf::Camera& c = m_.cameras[size_t(node.camera)];
    const std::string cw = gltf_at("cameras", size_t(node.camera));
    if (c.type != "perspective") {
      note(cw + ": " + c.type + ": not taken (perspective cameras only)");
      return;
    }
    const auto& pc = c.perspective;
    if (!(pc.yfov > 0 && pc.yfov < 3.14) || !(pc.znear > 0) ||
        (pc.zfar != 0 && !(pc.zfar > pc.znear)))
      fail(cw + ".perspective", "expected 0 < yfov < pi and 0 < znear < zfar");
    out_.cameras.push_back({glm::dvec3(world * glm::dvec4(0, 0, 0, 1)),
                            direction(world, {0, 0, -1}), direction(world, {0, 1, 0}), pc.yfov,
                            pc.znear, pc.zfar});
  }

  void add_light(int index, const std::string& where, const glm::dmat4& world) {
    if (index < 0 || index >= int(m_.lights.size()))
      fail(where + ".extensions.KHR_lights_punctual.light", "no such light");
    const tinygltf::Light& l = m_.lights[size_t(index)];
    const std::string lw = "KHR_lights_punctual." + gltf_at("lights", size_t(index));
    GltfLight g;
    g.name = l.name.empty() ? lw : l.name;
    g.type = l.type;
    if (g.type != "directional" && g.type != "point" && g.type != "spot")
      fail(lw + ".type", "expected directional, point or spot");
    for (size_t k = 0; k < 3 && k < l.color.size(); ++k) g.color[k] = l.color[k];
    for (const double c : g.color)
      if (!(c >= 0 && std::isfinite(c))) fail(lw + ".color", "expected non-negative numbers");
    if (!(l.intensity >= 0 && std::isfinite(l.intensity))) fail(lw + ".intensity", "expected >= 0");
    g.intensity = l.intensity;
    g.range = l.range;
    if (g.type == "spot") {
      g.inner_cone_rad = l.spot.innerConeAngle;
      g.outer_cone_rad = l.spot.outerConeAngle;
      if (!(g.outer_cone_rad > 0 && g.outer_cone_rad <= 1.5707963267948966))
        fail(lw + ".spot.outerConeAngle", "expected a number in (0, pi/2]");
      if (!(g.inner_cone_rad >= 0 && g.inner_cone_rad < g.outer_cone_rad))
        fail(lw + ".spot.innerConeAngle", "expected a number in [0, outerConeAngle)");
    }
    g.position = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
    g.direction = direction(world, {0, 0, -1});
    out_.lights.push_back(g);
  }

  void add_mesh(size_t mesh, const glm::dmat4& world) {
    const tinygltf::Mesh& me = m_.meshes[mesh];
    if (me.primitives.empty())
      fail(gltf_at("meshes", mesh), "expected primitives, an array of at least one");
    for (size_t p = 0; p < me.primitives.size(); ++p) {
      const std::string where = gltf_at("meshes", mesh) + gltf_at(".primitives", p);
      const tinygltf::Primitive& pr = me.primitives[p];
      if (pr.mode != kGltfTriangles && pr.mode != kGltfTriangleStrip &&
          pr.mode != kGltfTriangleFan) {
        if (noted_points_lines_.insert(mesh * 65536 + p).second)
          note(where + ": points or lines (mode " + std::to_string(pr.mode) + "): not drawn");
        continue;
      }
      if (!pr.targets.empty()) note(where + ": morph targets: the base shape is drawn");
      add_primitive(pr, where, world);
    }
  }

  // The primitive's texture coordinates for its material's base colour texture (TEXCOORD_n of
  // the texture's texCoord), one per POSITION; none when the material has no texture.
  std::vector<glm::dvec2> texcoords_of(const tinygltf::Primitive& pr, size_t count,
                                       const std::string& where) const {
    if (pr.material < 0 || pr.material >= int(out_.materials.size())) return {};
    const GltfMaterial& g = out_.materials[size_t(pr.material)];
    if (!g.base_color_texture) return {};
    const std::string name = "TEXCOORD_" + std::to_string(g.base_texture.texcoord);
    const auto at = pr.attributes.find(name);
    if (at == pr.attributes.end())
      fail(where + ".attributes", "no " + name + " for its material's base colour texture");
    std::vector<glm::dvec2> uv = acc_.texcoords(at->second, where + ".attributes." + name);
    if (uv.size() != count) fail(where + ".attributes." + name, "not one per POSITION");
    return uv;
  }

  void add_primitive(const tinygltf::Primitive& pr, const std::string& where,
                     const glm::dmat4& world) {
    const auto position = pr.attributes.find("POSITION");
    if (position == pr.attributes.end()) fail(where + ".attributes", "no POSITION");
    const std::vector<glm::dvec3> p =
        acc_.vec3s(position->second, where + ".attributes.POSITION", true);
    const auto normal = pr.attributes.find("NORMAL");
    std::vector<glm::dvec3> n;
    if (normal != pr.attributes.end()) {
      n = acc_.vec3s(normal->second, where + ".attributes.NORMAL", false);
      if (n.size() != p.size()) fail(where + ".attributes.NORMAL", "not one per POSITION");
    }
    const std::vector<glm::dvec2> uv = texcoords_of(pr, p.size(), where);
    std::vector<uint32_t> corners;
    if (pr.indices >= 0) {
      corners = acc_.indices(pr.indices, p.size(), where + ".indices");
    } else {
      corners.resize(p.size());
      for (size_t i = 0; i < p.size(); ++i) corners[i] = uint32_t(i);
    }
    if (pr.mode == kGltfTriangles && corners.size() % 3 != 0) {
      fail(where,
           std::to_string(corners.size()) + " corners for triangles (mode 4), not a multiple of 3");
    }
    const std::vector<uint32_t> tri = triangle_corners(pr.mode, corners);
    vertices_ += n.empty() ? tri.size() : p.size();
    if (vertices_ > kGltfMaxVertices) fail(where, "the file's mesh passes 2^26 vertices");
    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    if (!(std::fabs(det) > 1e-300)) fail(where, "its node's transform is singular");
    const glm::dmat3 normal_matrix = glm::inverseTranspose(linear);
    const bool mirror = det < 0;  // a mirroring transform turns the fronts round
    geometry::Mesh& m = part_of(pr.material, where);
    const auto place = [&](const glm::dvec3& v) {
      const glm::vec3 q(world * glm::dvec4(v, 1.0));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        fail(where + ".attributes.POSITION", "its node's transform takes it past float range");
      return q;
    };
    // Normals that are not directions (0, or not finite) leave the primitive flat-shaded.
    std::vector<glm::vec3> unit(n.size());
    for (size_t i = 0; i < n.size(); ++i) {
      const glm::dvec3 d = normal_matrix * n[i];
      const double len = glm::length(d);
      if (!(len > 0) || !std::isfinite(len)) {
        note(where + ".attributes.NORMAL: element " + std::to_string(i) +
             " is not a direction: the primitive is drawn with flat normals");
        n.clear();
        break;
      }
      unit[i] = glm::vec3(d / len);
    }
    if (!n.empty()) {
      const auto base = uint32_t(m.positions.size());
      m.uvs.resize(m.positions.size());
      for (size_t i = 0; i < p.size(); ++i) {
        m.positions.push_back(place(p[i]));
        m.normals.push_back(unit[i]);
        m.uvs.push_back(uv.empty() ? glm::vec2(0) : glm::vec2(uv[i]));
      }
      for (size_t i = 0; i + 2 < tri.size(); i += 3) {
        m.indices.insert(m.indices.end(), {base + tri[i], base + tri[i + (mirror ? 2 : 1)],
                                           base + tri[i + (mirror ? 1 : 2)]});
      }
      return;
    }
    // No normals: flat ones, as glTF asks (each triangle its own three vertices).
    for (size_t i = 0; i + 2 < tri.size(); i += 3) {
      glm::vec3 a = place(p[tri[i]]), b = place(p[tri[i + 1]]), c = place(p[tri[i + 2]]);
      const auto uv_at = [&](size_t k) {
        return uv.empty() ? glm::vec2(0) : glm::vec2(uv[tri[k]]);
      };
      glm::vec2 ta = uv_at(i), tb = uv_at(i + 1), tc = uv_at(i + 2);
      if (mirror) std::swap(b, c), std::swap(tb, tc);
      // In double: a float cross product of far or tiny coordinates can overflow or vanish.
      const glm::dvec3 d = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
      const double len = glm::length(d);
      const glm::vec3 f = len > 0 && std::isfinite(len) ? glm::vec3(d / len) : glm::vec3(0, 0, 1);
      const auto base = uint32_t(m.positions.size());
      m.positions.insert(m.positions.end(), {a, b, c});
      m.normals.insert(m.normals.end(), {f, f, f});
      m.uvs.resize(base);
      m.uvs.insert(m.uvs.end(), {ta, tb, tc});
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
  }

  const tinygltf::Model& m_;
  const std::string& file_;
  const std::string& json_path_;
  const JsonReader& r_;
  const GltfPlace at_;
  const std::map<int, std::string>& data_uri_images_;
  GltfAccessors acc_;
  GltfMesh out_;
  size_t vertices_ = 0;
  std::set<int> on_path_;
  std::set<size_t> noted_points_lines_;
};

// tinygltf's file system with every read refused: a buffer must be inside the bytes given.
bool no_file(const std::string&, void*) {
  return false;
}
std::string same_path(const std::string& p, void*) {
  return p;
}
bool no_read(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  *err = "buffer " + path + " is in another file";
  return false;
}
bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// Images are decoded by the materials (gltf_materials.h): a data URI's bytes are kept, by image
// index, and a buffer view's left for gltf_texture to read with its range checked (tinygltf
// hands over the view's bytes without checking that they lie inside their buffer).
bool keep_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                const unsigned char* bytes, int size, void* data_uri_images) {
  if (image->bufferView < 0 && size > 0) {
    (*static_cast<std::map<int, std::string>*>(data_uri_images))[index] =
        std::string(reinterpret_cast<const char*>(bytes), size_t(size));
  }
  return true;
}

GltfMesh parse(const std::string& bytes, const std::string& file, const std::string& base_dir,
               bool files, const std::string& json_path, const JsonReader& r) {
  tinygltf::TinyGLTF loader;
  std::map<int, std::string> data_uri_images;
  loader.SetImageLoader(&keep_image, &data_uri_images);
  if (!files) {
    tinygltf::FsCallbacks none;
    none.FileExists = &no_file;
    none.ExpandFilePath = &same_path;
    none.ReadWholeFile = &no_read;
    none.WriteWholeFile = &no_write;
    none.user_data = nullptr;
    loader.SetFsCallbacks(none);
  }
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data,
                                                       unsigned(bytes.size()), base_dir)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                      unsigned(bytes.size()), base_dir);
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    r.fail(json_path, "cannot read glTF file " + file + (err.empty() ? "" : ": " + err));
  }
  return Builder(model, data_uri_images, {file, json_path, r, files}).build();
}

}  // namespace

void note_untaken(const GltfMesh& g, const std::string& file, bool camera, bool lights,
                  std::vector<std::string>* notes) {
  if (!camera && !g.cameras.empty())
    notes->push_back(file + ": cameras (" + std::to_string(g.cameras.size()) + "): not taken");
  if (!lights && !g.lights.empty())
    notes->push_back(file + ": KHR_lights_punctual lights (" + std::to_string(g.lights.size()) +
                     "): not taken");
}

GltfMesh load_gltf(const std::string& file, const std::string& json_path, const JsonReader& r) {
  const std::string bytes = read_mesh_file(file, "glTF", json_path, r);
  const std::string dir = std::filesystem::path(file).parent_path().string();
  return parse(bytes, file, dir.empty() ? "." : dir, true, json_path, r);
}

GltfMesh load_gltf_bytes(const std::string& bytes, const std::string& file,
                         const std::string& json_path, const JsonReader& r) {
  return parse(bytes, file, "", false, json_path, r);
}

}  // namespace spectrast::scene
