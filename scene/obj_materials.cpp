#include "scene/obj_materials.h"

#include <algorithm>
#include <filesystem>

#include "scene/kd_texture.h"

namespace spectrast::scene {
namespace {

spectral::Spectrum reflectance(const double rgb[3], const SpectrumParser& spectra,
                               const std::string& path) {
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(rgb[k], 0.0, 1.0);
  return spectra.colour(spectral::kSrgb, c, SpectrumUse::kReflectance, path);
}

}  // namespace

spectral::Material material_from_mtl(const ObjMaterial& m, const SpectrumParser& spectra,
                                     const JsonReader& r, const std::string& q,
                                     const std::string& obj_file, Scene& scene) {
  const std::string path = r.file() + ": " + q;
  spectral::Material out;
  out.model = spectral::Model::kPhong;
  out.shininess = std::clamp(m.ns, 1.0, 1e6);
  out.kd = reflectance(m.kd, spectra, path);
  if (!m.diffuse_texture.empty()) {
    const std::string file =
        (std::filesystem::path(obj_file).parent_path() / m.diffuse_texture).string();
    double kd[3];
    for (int c = 0; c < 3; ++c) kd[c] = std::clamp(m.kd[c], 0.0, 1.0);
    out.kd_texture =
        add_kd_texture(scene, path + ": " + obj_file + ": material \"" + m.name + "\": map_Kd",
                       file, read_mesh_file(file, "image", q, r), kd, {});
  }
  if (std::max({m.ks[0], m.ks[1], m.ks[2]}) > 0)
    out.ks = {spectral::SpecularKind::kConstant, reflectance(m.ks, spectra, path), {}};
  return out;
}

std::vector<Object> obj_objects(const JsonReader& r, const Json& j, const std::string& p,
                                const SpectrumParser& spectra, Scene& scene) {
  const std::string q = child(child(p, "mesh"), "obj");
  const std::string file = spectra.resolve(r.string(j["mesh"]["obj"], q));
  ObjFile f = load_obj_parts(file, q, r);
  std::vector<Object> out;
  std::vector<int> made(f.materials.size(), -1);
  for (ObjPart& part : f.parts) {
    if (part.material < 0) {
      r.fail(child(p, "material"), file +
                                       ": faces without a usemtl material: give the entry a "
                                       "\"material\" (it then draws every face)");
    }
    const ObjMaterial& m = f.materials[size_t(part.material)];
    int& index = made[size_t(part.material)];
    if (index < 0) {
      scene.materials.push_back(material_from_mtl(m, spectra, r, q, file, scene));
      scene.material_names.push_back(file + "#" + m.name);
      if (scene.materials.size() > spectral::kMaxMaterials)
        r.fail(q, "the OBJ file's materials pass the scene's 32");
      index = int(scene.materials.size() - 1);
    }
    Object o;
    o.material = uint32_t(index);
    o.mesh = std::move(part.mesh);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace spectrast::scene
