#include "scene/gltf_objects.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "scene/gltf_loader.h"
#include "scene/gltf_materials.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace spectrast::scene {

namespace {

void take_camera(const GltfMesh& g, const std::string& file, const std::string& p,
                 const glm::mat4& t, const JsonReader& r, Camera* out) {
  if (g.cameras.empty()) r.fail(p, file + " has no perspective camera to take");
  const GltfCamera& c = g.cameras.front();
  const glm::vec3 eye(t * glm::vec4(glm::vec3(c.eye), 1));
  const glm::vec3 forward = glm::normalize(glm::mat3(t) * glm::vec3(c.forward));
  out->type = CameraType::kPerspective;
  out->eye = eye;
  out->target = eye + forward;
  out->up = glm::normalize(glm::mat3(t) * glm::vec3(c.up));
  out->fov_y_deg = float(c.yfov_rad * 180 / 3.14159265358979323846);
  out->near_plane = float(c.znear);
  // Without a far plane (glTF's infinite projection) depth takes 10^5 times the near distance.
  out->far_plane = float(c.zfar > 0 ? c.zfar : c.znear * 1e5);
}

void take_lights(const GltfMesh& g, const std::string& file, const std::string& p,
                 const glm::mat4& t, const GltfObjectContext& c) {
  for (const GltfLight& l : g.lights) {
    const std::string who = file + ": light \"" + l.name + "\"";
    if (l.range > 0) c.scene.notes.push_back(who + ": its range is not applied (1/r^2 everywhere)");
    spectral::Light s;
    s.spectrum =
        c.spectra.colour(spectral::kSrgb, l.color, SpectrumUse::kLight, c.reader.file() + ": " + p);
    s.irradiance = l.intensity;
    if (l.type == "directional") {
      s.type = spectral::LightType::kDirectional;
      const glm::vec3 d = glm::normalize(glm::mat3(t) * glm::vec3(l.direction));
      s.direction = {d.x, d.y, d.z};
    } else {
      s.type = l.type == "spot" ? spectral::LightType::kSpot : spectral::LightType::kPoint;
      const glm::vec3 q(t * glm::vec4(glm::vec3(l.position), 1));
      s.position = {q.x, q.y, q.z};
      const glm::vec3 d = glm::normalize(glm::mat3(t) * glm::vec3(l.direction));
      s.direction = {d.x, d.y, d.z};
      s.cos_inner = std::cos(l.inner_cone_rad);
      s.cos_outer = std::cos(l.outer_cone_rad);
    }
    c.scene.lights.push_back(s);
  }
}

}  // namespace

std::vector<Object> gltf_objects(const Json& j, const std::string& p, const glm::mat4& placement,
                                 const GltfObjectContext& c) {
  const JsonReader& r = c.reader;
  Scene& scene = c.scene;
  r.expect_keys(
      j, p, {"gltf", "materials", "camera", "lights", "translate", "rotate_deg", "scale", "spin"});
  const std::string file = c.spectra.resolve(r.string(j["gltf"], child(p, "gltf")));
  GltfMesh g = load_gltf(file, child(p, "gltf"), r);
  scene.notes.insert(scene.notes.end(), g.notes.begin(), g.notes.end());
  const bool camera = j.contains("camera") && r.boolean(j["camera"], child(p, "camera"));
  const bool lights = j.contains("lights") && r.boolean(j["lights"], child(p, "lights"));
  note_untaken(g, file, camera, lights, &scene.notes);
  if (camera) take_camera(g, file, child(p, "camera"), placement, r, &scene.camera);
  if (lights) take_lights(g, file, child(p, "lights"), placement, c);
  const auto gltf_name = [&](int m) {
    return m < 0 ? std::string("default") : g.materials[size_t(m)].name;
  };
  std::map<std::string, uint32_t> replaced;
  if (j.contains("materials")) {
    const std::string mp = child(p, "materials");
    r.expect_object(j["materials"], mp);
    for (const auto& [name, v] : j["materials"].items()) {
      bool found = false;
      std::vector<std::string> names;
      for (const GltfPart& part : g.parts) {
        names.push_back(gltf_name(part.material));
        found = found || names.back() == name;
      }
      if (!found) {
        const std::string guess = nearest(name, names);
        r.fail(child(mp, name), file + " draws no material \"" + name + "\"" +
                                    (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)"));
      }
      replaced[name] = c.material_index(v, child(mp, name));
    }
  }
  // Materials with the same parameters are one spectral material (CAD exports repeat them).
  std::map<std::string, uint32_t> made;
  std::vector<Object> out;
  for (GltfPart& part : g.parts) {
    Object o;
    const std::string name = gltf_name(part.material);
    if (replaced.count(name)) {
      o.material = replaced[name];
    } else {
      GltfMaterial defaults;  // glTF's default material (section 3.9.6)
      defaults.name = "default";
      const GltfMaterial& gm = part.material < 0 ? defaults : g.materials[size_t(part.material)];
      char numbers[256];
      std::snprintf(numbers, sizeof numbers, "%.9g %.9g %.9g %.9g %.9g %s", gm.base_color[0],
                    gm.base_color[1], gm.base_color[2], gm.metallic, gm.roughness,
                    gm.metal.c_str());
      std::string key = numbers;
      if (gm.base_color_texture) {  // the same image through another sampler is another texture
        const spectral::TextureSampler& s = gm.base_texture.sampler;
        key += " " + gm.base_texture.image + " " + std::to_string(int(s.wrap_s)) +
               std::to_string(int(s.wrap_t)) + std::to_string(int(s.mag)) +
               std::to_string(int(s.min)) + std::to_string(int(s.mip));
      }
      note_gltf_material(gm, file, &scene.notes);
      if (gltf_masked_out(gm)) {
        scene.notes.push_back(file + ": material \"" + name +
                              "\": its alpha is below its MASK cutoff: not drawn");
        continue;
      }
      if (!made.count(key)) {
        const std::string mp = child(p, "gltf");
        scene.materials.push_back(
            material_from_gltf(gm, c.spectra, c.lib, r.file() + ": " + mp, file, scene));
        scene.material_names.push_back(file + "#" + name);
        if (scene.materials.size() > spectral::kMaxMaterials)
          r.fail(mp, "the glTF file's distinct materials pass the scene's 32");
        made[key] = uint32_t(scene.materials.size() - 1);
      }
      o.material = made[key];
    }
    o.mesh = std::move(part.mesh);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace spectrast::scene
