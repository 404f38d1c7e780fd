#include "scene/gltf_objects.h"

#include <cstdio>
#include <map>

#include "scene/gltf_loader.h"
#include "scene/gltf_materials.h"

namespace spectrast::scene {

std::vector<Object> gltf_objects(const Json& j, const std::string& p, const GltfObjectContext& c) {
  const JsonReader& r = c.reader;
  Scene& scene = c.scene;
  r.expect_keys(j, p, {"gltf", "materials", "translate", "rotate_deg", "scale", "spin"});
  const std::string file = c.spectra.resolve(r.string(j["gltf"], child(p, "gltf")));
  GltfMesh g = load_gltf(file, child(p, "gltf"), r);
  scene.notes.insert(scene.notes.end(), g.notes.begin(), g.notes.end());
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
      char key[256];
      std::snprintf(key, sizeof key, "%.9g %.9g %.9g %.9g %.9g %s", gm.base_color[0],
                    gm.base_color[1], gm.base_color[2], gm.metallic, gm.roughness,
                    gm.metal.c_str());
      note_gltf_material(gm, file, &scene.notes);
      if (!made.count(key)) {
        const std::string mp = child(p, "gltf");
        scene.materials.push_back(material_from_gltf(gm, c.spectra, c.lib, r.file() + ": " + mp));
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
