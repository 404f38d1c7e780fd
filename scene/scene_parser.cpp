#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/gltf_objects.h"
#include "scene/light_parser.h"
#include "scene/mesh_loader.h"
#include "scene/obj_materials.h"
#include "scene/scene.h"
#include "scene/spectrum_parser.h"
#include "scene/texture_parser.h"

namespace spectrast::scene {
namespace {

class Parser {
 public:
  Parser(const std::string& file, const platform::SpectralLibrary& lib, Scene& scene)
      : r_(file), lib_(lib), scene_(scene), spectra_(r_, lib, scene, folder_of(file)) {}

  void parse(const Json& root) {
    // "$schema" is for editors that validate against scenes/scene.schema.json.
    r_.expect_keys(
        root, "",
        {"$schema", "image", "camera", "spectral", "lights", "materials", "objects", "animation"});
    if (root.contains("animation")) animation(root["animation"], "/animation");
    if (root.contains("image")) image(root["image"], "/image");
    if (root.contains("camera")) camera(root["camera"], "/camera");
    if (root.contains("spectral")) mode(root["spectral"], "/spectral");
    // Lights may also come from a glTF file an object takes ("lights": true), so the count is
    // checked once the objects are read.
    const bool gltf_lights = takes_gltf(root, "lights");
    camera_given_ = root.contains("camera");
    if (root.contains("lights") || !gltf_lights) {
      if (!root.contains("lights") || !root["lights"].is_array() ||
          (root["lights"].empty() && !gltf_lights)) {
        r_.fail("/lights", "expected an array of at least one light");
      }
      for (size_t i = 0; i < root["lights"].size(); ++i)
        parse_light(r_, spectra_, root["lights"][i], child("/lights", i), &scene_.lights);
    }
    if (!root.contains("materials")) r_.fail("/materials", "expected an object of named materials");
    r_.expect_object(root["materials"], "/materials");
    for (const auto& [name, m] : root["materials"].items())
      material(name, m, child("/materials", name));
    if (scene_.materials.size() > spectral::kMaxMaterials)
      r_.fail("/materials", "at most 32 materials");
    if (!root.contains("objects") || !root["objects"].is_array()) {
      r_.fail("/objects", "expected an array of objects");
    }
    for (size_t i = 0; i < root["objects"].size(); ++i)
      object(root["objects"][i], child("/objects", i));
    if (scene_.lights.empty()) r_.fail("/lights", "no lights: the glTF files taken have none");
    if (scene_.lights.size() > spectral::kMaxLights) r_.fail("/lights", "at most 8 lights");
  }

  // Whether an object takes a glTF file's `what` ("camera" or "lights": true).
  static bool takes_gltf(const Json& root, const char* what) {
    if (!root.contains("objects") || !root["objects"].is_array()) return false;
    for (const Json& o : root["objects"])
      if (o.is_object() && o.contains("gltf") && o.contains(what) && o[what].is_boolean() &&
          o[what].get<bool>())
        return true;
    return false;
  }

 private:
  static std::string folder_of(const std::string& file) {
    const size_t slash = file.find_last_of('/');
    return slash == std::string::npos ? "" : file.substr(0, slash);
  }

  void image(const Json& j, const std::string& p) {
    r_.expect_keys(j, p, {"width", "height", "samples", "exposure", "color_space", "adapt"});
    Image& im = scene_.image;
    if (j.contains("width"))
      im.width = int32_t(r_.integer_in(j["width"], child(p, "width"), 1, 4096));
    if (j.contains("height"))
      im.height = int32_t(r_.integer_in(j["height"], child(p, "height"), 1, 4096));
    if (j.contains("samples")) {
      im.samples = int32_t(r_.integer_in(j["samples"], child(p, "samples"), 1, 4));
      if (im.samples != 1 && im.samples != 4) r_.fail(child(p, "samples"), "expected 1 or 4");
    }
    if (j.contains("exposure"))
      im.exposure = r_.number_in(j["exposure"], child(p, "exposure"), 1e-12, 1e12);
    if (j.contains("color_space")) {
      const std::string cs =
          r_.choice(j["color_space"], child(p, "color_space"), {"srgb", "rec2020", "display-p3"});
      im.color_space = cs == "srgb"      ? &spectral::kSrgb
                       : cs == "rec2020" ? &spectral::kRec2020
                                         : &spectral::kDisplayP3;
    }
    if (j.contains("adapt")) im.adapt = r_.boolean(j["adapt"], child(p, "adapt"));
  }

  void camera(const Json& j, const std::string& p) {
    r_.expect_object(j, p);
    const std::string type = j.contains("type")
                                 ? r_.choice(j["type"], child(p, "type"), {"perspective", "screen"})
                                 : std::string("perspective");
    Camera& c = scene_.camera;
    if (type == "screen") {
      r_.expect_keys(j, p, {"type"});
      c.type = CameraType::kScreen;
      return;
    }
    r_.expect_keys(j, p, {"type", "eye", "target", "up", "fov_y_deg", "near", "far"});
    if (j.contains("eye")) c.eye = r_.vec3(j["eye"], child(p, "eye"));
    if (j.contains("target")) c.target = r_.vec3(j["target"], child(p, "target"));
    if (j.contains("up")) c.up = r_.vec3(j["up"], child(p, "up"));
    if (j.contains("fov_y_deg"))
      c.fov_y_deg = float(r_.number_in(j["fov_y_deg"], child(p, "fov_y_deg"), 1, 179));
    if (j.contains("near"))
      c.near_plane = float(r_.number_in(j["near"], child(p, "near"), 1e-6, 1e6));
    if (j.contains("far")) c.far_plane = float(r_.number_in(j["far"], child(p, "far"), 1e-5, 1e9));
    if (!(c.far_plane > c.near_plane)) r_.fail(child(p, "far"), "far must exceed near");
    if (glm::length(c.target - c.eye) == 0)
      r_.fail(child(p, "target"), "target must differ from eye");
    const glm::vec3 view = glm::normalize(c.target - c.eye);
    if (!(glm::length(c.up) > 0) ||
        glm::length(glm::cross(view, c.up / glm::length(c.up))) < 1e-6f) {
      r_.fail(child(p, "up"), std::string("up must not be zero or parallel to the view direction "
                                          "(eye to target)") +
                                  (j.contains("up") ? "" : "; it is [0, 1, 0] when not given"));
    }
  }

  void mode(const Json& j, const std::string& p) {
    r_.expect_keys(j, p, {"mode", "bands", "range_nm"});
    if (!j.contains("mode")) r_.fail(child(p, "mode"), "expected reference, sampled or baked");
    const std::string m = r_.choice(j["mode"], child(p, "mode"), {"reference", "sampled", "baked"});
    spectral::ModeSpec& s = scene_.mode;
    s.mode = m == "reference" ? spectral::Mode::kReference
             : m == "baked"   ? spectral::Mode::kBaked
                              : spectral::Mode::kSampled;
    if (j.contains("bands"))
      s.bands = uint32_t(r_.integer_in(j["bands"], child(p, "bands"), 1, 95));
    if (j.contains("range_nm")) {
      const Json& r = j["range_nm"];
      if (!r.is_array() || r.size() != 2)
        r_.fail(child(p, "range_nm"), "expected [low, high] in nm");
      s.lo_nm = r_.number_in(r[0], child(child(p, "range_nm"), size_t{0}), 300, 900);
      s.hi_nm = r_.number_in(r[1], child(child(p, "range_nm"), 1), 300, 900);
      if (!(s.hi_nm > s.lo_nm)) r_.fail(child(p, "range_nm"), "high must exceed low");
    }
  }

  spectral::Specular specular(const Json& j, const std::string& p) {
    if (!j.is_object() || j.contains("nm") || j.contains("file") || j.contains("blackbody") ||
        j.contains("gaussian")) {
      return {
          spectral::SpecularKind::kConstant, spectra_.parse(j, p, SpectrumUse::kReflectance), {}};
    }
    if (j.contains("schlick")) {
      r_.expect_keys(j, p, {"schlick"});
      return {spectral::SpecularKind::kSchlick,
              spectra_.parse(j["schlick"], child(p, "schlick"), SpectrumUse::kReflectance),
              {}};
    }
    if (!j.contains("fresnel"))
      r_.fail(p, "expected a spectrum, {\"schlick\": F0} or {\"fresnel\": ...}");
    const std::string kind =
        r_.choice(j["fresnel"], child(p, "fresnel"), {"conductor", "dielectric"});
    if (kind == "dielectric") {
      r_.expect_keys(j, p, {"fresnel", "eta"});
      if (!j.contains("eta")) r_.fail(child(p, "eta"), "a dielectric needs eta");
      const spectral::Spectrum eta =
          spectra_.parse(j["eta"], child(p, "eta"), SpectrumUse::kOpticalConstant);
      return {spectral::SpecularKind::kDielectric, eta, {}};
    }
    r_.expect_keys(j, p, {"fresnel", "metal", "eta", "kappa"});
    if (j.contains("metal")) {
      const std::string metal = r_.choice(j["metal"], child(p, "metal"), {"Au", "Ag", "Cu", "Al"});
      const platform::MetalConstants* m = lib_.metal(metal);
      return {spectral::SpecularKind::kConductor, spectral::Spectrum::table(m->n.view()),
              spectral::Spectrum::table(m->k.view())};
    }
    if (!j.contains("eta") || !j.contains("kappa"))
      r_.fail(p, "a conductor needs \"metal\", or \"eta\" and \"kappa\"");
    return {spectral::SpecularKind::kConductor,
            spectra_.parse(j["eta"], child(p, "eta"), SpectrumUse::kOpticalConstant),
            spectra_.parse(j["kappa"], child(p, "kappa"), SpectrumUse::kOpticalConstant)};
  }

  // k_d + k_s at normal incidence (k_s itself, Schlick's F0, or Fresnel's
  // ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2)) at most 1 at every wavelength: a surface reflects no
  // more than it receives.
  // `texture_peak` >= 0: kd is a texture, whose largest k_d (any texel, any wavelength) it is.
  void check_energy(const spectral::Material& m, const std::string& p,
                    double texture_peak = -1) const {
    double worst = 0, worst_nm = 0;
    for (int nm = 360; nm <= 830; ++nm) {
      double ks = 0;
      const double a = m.ks.a.at(nm), b = m.ks.b.at(nm);
      switch (m.ks.kind) {
        case spectral::SpecularKind::kConstant:
        case spectral::SpecularKind::kSchlick:
          ks = a;
          break;
        case spectral::SpecularKind::kDielectric:
        case spectral::SpecularKind::kConductor:
          ks = ((a - 1) * (a - 1) + b * b) / ((a + 1) * (a + 1) + b * b);
          break;
        default:
          break;
      }
      const double sum = m.kd.at(nm) + ks;
      if (sum > worst) worst = sum, worst_nm = nm;
    }
    if (worst > 1 + 1e-9) {
      char what[224];
      if (texture_peak >= 0) {
        std::snprintf(what, sizeof what,
                      "the texture's largest kd (%.4g, over its texels and 360-830 nm) plus ks at "
                      "normal incidence reaches %.4g: a surface cannot reflect more than it "
                      "receives (lower the texture's factor)",
                      texture_peak, worst);
      } else {
        std::snprintf(what, sizeof what,
                      "kd + ks at normal incidence reaches %.4g at %.0f nm: a surface cannot "
                      "reflect more than it receives (lower kd)",
                      worst, worst_nm);
      }
      r_.fail(p, what);
    }
  }

  void material(const std::string& name, const Json& j, const std::string& p) {
    r_.expect_keys(j, p, {"model", "kd", "ks", "shininess"});
    spectral::Material m;
    const std::string model = j.contains("model") ? r_.choice(j["model"], child(p, "model"),
                                                              {"lambert", "phong", "blinn"})
                                                  : std::string("lambert");
    m.model = model == "phong"   ? spectral::Model::kPhong
              : model == "blinn" ? spectral::Model::kBlinn
                                 : spectral::Model::kLambert;
    double texture_peak = 0;
    if (j.contains("kd") && is_texture(j["kd"])) {
      const KdTexture& t = parse_kd_texture(r_, j["kd"], child(p, "kd"), spectra_, scene_);
      m.kd_texture = &t.texture;
      texture_peak = t.peak_kd;
    } else {
      m.kd = j.contains("kd") ? spectra_.parse(j["kd"], child(p, "kd"), SpectrumUse::kReflectance)
                              : spectral::Spectrum::constant(0);
    }
    if (j.contains("ks")) m.ks = specular(j["ks"], child(p, "ks"));
    if (m.kd_texture != nullptr) {  // checked with the largest k_d of any texel, everywhere
      spectral::Material bound = m;
      bound.kd = spectral::Spectrum::constant(texture_peak);
      check_energy(bound, p, texture_peak);
    } else {
      check_energy(m, p);
    }
    if (j.contains("shininess"))
      m.shininess = r_.number_in(j["shininess"], child(p, "shininess"), 1, 1e6);
    scene_.material_names.push_back(name);
    scene_.materials.push_back(m);
  }

  glm::mat4 transform(const Json& j, const std::string& p) {
    glm::mat4 t(1);
    if (j.contains("translate"))
      t = glm::translate(t, r_.vec3(j["translate"], child(p, "translate")));
    if (j.contains("rotate_deg")) {
      const glm::vec3 r = r_.vec3(j["rotate_deg"], child(p, "rotate_deg"));
      t = glm::rotate(t, glm::radians(r.z), {0, 0, 1});
      t = glm::rotate(t, glm::radians(r.y), {0, 1, 0});
      t = glm::rotate(t, glm::radians(r.x), {1, 0, 0});
    }
    if (j.contains("scale")) {
      const Json& s = j["scale"];
      const glm::vec3 v = s.is_number() ? glm::vec3(float(r_.number(s, child(p, "scale"))))
                                        : r_.vec3(s, child(p, "scale"));
      if (v.x == 0 || v.y == 0 || v.z == 0) r_.fail(child(p, "scale"), "scale must not be zero");
      t = glm::scale(t, v);
    }
    return t;
  }

  void animation(const Json& j, const std::string& p) {
    r_.expect_keys(j, p, {"frames", "orbit_turns"});
    Animation& a = scene_.animation;
    if (j.contains("frames"))
      a.frames = uint32_t(r_.integer_in(j["frames"], child(p, "frames"), 1, 100000));
    if (j.contains("orbit_turns"))
      a.orbit_turns = r_.number_in(j["orbit_turns"], child(p, "orbit_turns"), -1000, 1000);
  }

  Spin spin(const Json& j, const std::string& p) {
    r_.expect_keys(j, p, {"axis", "turns"});
    Spin s;
    if (j.contains("axis")) {
      const glm::vec3 a = r_.vec3(j["axis"], child(p, "axis"));
      if (!(glm::length(a) > 0)) r_.fail(child(p, "axis"), "the axis must not be zero");
      s.axis = glm::normalize(a);
    }
    if (j.contains("turns")) s.turns = r_.number_in(j["turns"], child(p, "turns"), -1000, 1000);
    return s;
  }

  // The object's transform and spin applied to o's mesh, and o added to the scene.
  void place(Object o, const Json& j, const std::string& p) {
    const glm::mat4 t = transform(j, p);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(t)));
    for (auto& v : o.mesh.positions) v = glm::vec3(t * glm::vec4(v, 1));
    for (auto& n : o.mesh.normals) n = glm::normalize(normal_matrix * n);
    if (j.contains("spin")) o.spin = spin(j["spin"], child(p, "spin"));
    scene_.objects.push_back(std::move(o));
  }

  uint32_t material_index(const Json& j, const std::string& p) const {
    const std::string name = r_.string(j, p);
    const auto it = std::find(scene_.material_names.begin(), scene_.material_names.end(), name);
    if (it == scene_.material_names.end()) {
      const std::string guess = nearest(name, scene_.material_names);
      r_.fail(p, "unknown material \"" + name + "\"" +
                     (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)"));
    }
    return uint32_t(it - scene_.material_names.begin());
  }

  void object(const Json& j, const std::string& p) {
    if (j.is_object() && j.contains("gltf")) {
      const auto index = [this](const Json& name, const std::string& at) {
        return material_index(name, at);
      };
      if (camera_given_ && j.contains("camera") && j["camera"].is_boolean() &&
          j["camera"].get<bool>()) {
        r_.fail(child(p, "camera"), "the scene gives its camera (/camera): take one or the other");
      }
      for (Object& o : gltf_objects(j, p, transform(j, p), {r_, lib_, spectra_, scene_, index}))
        place(std::move(o), j, p);
      return;
    }
    r_.expect_keys(j, p, {"mesh", "material", "translate", "rotate_deg", "scale", "spin"});
    const bool obj = j.contains("mesh") && j["mesh"].is_object() && j["mesh"].contains("obj");
    if (obj && !j.contains("material")) {  // the file's MTL materials (obj_materials.h)
      for (Object& o : obj_objects(r_, j, p, spectra_, scene_)) place(std::move(o), j, p);
      return;
    }
    if (!j.contains("material")) r_.fail(child(p, "material"), "expected the name of a material");
    Object o;
    o.material = material_index(j["material"], child(p, "material"));
    if (!j.contains("mesh")) r_.fail(child(p, "mesh"), "expected a mesh");
    o.mesh = load_mesh(r_, j["mesh"], child(p, "mesh"), spectra_, &scene_.notes);
    place(std::move(o), j, p);
  }

  JsonReader r_;
  const platform::SpectralLibrary& lib_;
  Scene& scene_;
  SpectrumParser spectra_;
  bool camera_given_ = false;
};

}  // namespace

uint32_t Scene::triangle_count() const {
  uint32_t n = 0;
  for (const Object& o : objects) n += o.mesh.triangle_count();
  return n;
}

spectral::Xyz Scene::scene_white() const {
  return lights.empty() ? spectral::Xyz{} : spectral::reference_xyz(*observer, lights[0].spectrum);
}

std::unique_ptr<Scene> parse_scene(const std::string& text, const std::string& path,
                                   const platform::SpectralLibrary& lib) {
  // Byte offset to line:column (1-based).
  auto place = [&](size_t byte) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return path + ":" + std::to_string(line) + ":" + std::to_string(column);
  };
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::string what = e.what();
    const size_t at = what.find("syntax error");
    throw SceneError(place(e.byte) + ": JSON " +
                     (at == std::string::npos ? what : what.substr(at)));
  } catch (const Json::exception& e) {  // e.g. a number too large for a double: 1e999
    const std::string what = e.what();
    const size_t quote = what.find('\''), end = what.rfind('\'');
    const std::string token =
        quote != std::string::npos && end > quote ? what.substr(quote + 1, end - quote - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    const size_t bracket = what.find("] ");
    throw SceneError((at == std::string::npos ? path : place(at + 1)) + ": JSON " +
                     (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                     " (not a finite number)");
  }
  auto scene = std::make_unique<Scene>();
  scene->path = path;
  scene->observer = &lib.observer();
  Parser(path, lib, *scene).parse(root);
  return scene;
}

std::unique_ptr<Scene> load_scene(const std::string& path, const platform::SpectralLibrary& lib) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, lib);
}

}  // namespace spectrast::scene
