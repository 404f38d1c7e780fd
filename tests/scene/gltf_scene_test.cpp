// A glTF file taken whole by a scene (objects: [{"gltf": FILE}]): one object per glTF material,
// each material mapped by gltf_materials.h's stated rules or replaced by name with a scene one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "apps/cli_common.h"
#include "platform/color_difference.h"
#include "scene/gltf_materials.h"
#include "scene/scene.h"
#include "scene/scene_error.h"

namespace {

using namespace spectrast;

// Primitives (the same triangle, facing +z) with materials "Red" (a dielectric), "Gold"
// (metallic, gold's colour), "Copper" (metallic, its metal named in extras) and "Hidden" (alpha
// mode MASK, its alpha below the cutoff).
// cone: the spot light's "spot" object (KHR_lights_punctual: half angles in radians).
std::string write_gltf(const nlohmann::json& cone = {{"innerConeAngle", 0.2},
                                                     {"outerConeAngle", 0.5}}) {
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::string bin(reinterpret_cast<const char*>(tri), sizeof tri);
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < bin.size(); i += 3) {  // 36 bytes: whole groups
    const uint32_t v =
        uint32_t(uint8_t(bin[i])) << 16 | uint32_t(uint8_t(bin[i + 1])) << 8 | uint8_t(bin[i + 2]);
    for (int s = 18; s >= 0; s -= 6) b64 += k[v >> s & 63];
  }
  const auto prim = [](int material) {
    return nlohmann::json{{"attributes", {{"POSITION", 0}}}, {"material", material}};
  };
  const nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + b64}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}}},
      {"materials",
       {{{"name", "Red"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.8, 0.1, 0.05, 1}},
           {"metallicFactor", 0},
           {"roughnessFactor", 0.5}}},
         {"doubleSided", true}},
        {{"name", "Gold"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1.0, 0.71, 0.29, 1}},
           {"metallicFactor", 1},
           {"roughnessFactor", 0.3}}}},
        {{"name", "Copper"},
         {"pbrMetallicRoughness", {{"metallicFactor", 1}}},
         {"alphaMode", "MASK"},
         {"extras", {{"spectrast_metal", "Cu"}}}},
        {{"name", "Hidden"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.2}}}},
         {"alphaMode", "MASK"}}}},
      {"meshes", {{{"primitives", {prim(0), prim(1), prim(2), prim(3)}}}}},
      {"cameras",
       {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 50}}}}}},
      {"extensionsUsed", {"KHR_lights_punctual"}},
      {"extensions",
       {{"KHR_lights_punctual",
         {{"lights",
           {{{"name", "sun"}, {"type", "directional"}, {"color", {1, 0.5, 0.25}}, {"intensity", 3}},
            {{"name", "bulb"}, {"type", "point"}, {"intensity", 2}, {"range", 10}},
            {{"name", "cone"}, {"type", "spot"}, {"spot", cone}}}}}}}},
      // The camera 5 along +z looking down -z; the sun pointing down (its -z turned to -y by a
      // quarter turn about x); the bulb at (1, 2, 3); the cone at (0, 4, 0) pointing down.
      {"nodes",
       {{{"mesh", 0}},
        {{"camera", 0}, {"translation", {0, 0, 5}}},
        {{"rotation", {-0.7071067811865476, 0, 0, 0.7071067811865476}},
         {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
        {{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
        {{"translation", {0, 4, 0}},
         {"rotation", {-0.7071067811865476, 0, 0, 0.7071067811865476}},
         {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}}}},
      {"scenes", {{{"nodes", {0, 1, 2, 3, 4}}}}},
  };
  const std::string path = testing::TempDir() + "materials.gltf";
  std::ofstream(path) << j.dump();
  return path;
}

std::unique_ptr<scene::Scene> scene_with(const std::string& object, bool camera_and_light = true) {
  static const auto lib = apps::load_library();
  const std::string own = camera_and_light ? R"(
    "camera": {"type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1], "spectrum": "CIE-D65"}],)"
                                           : "";
  const std::string text = "{" + own + R"(
    "materials": {"paint": {"model": "lambert", "kd": 0.5}},
    "objects": [)" + object +
                           "]}";
  return scene::parse_scene(text, "test.json", *lib);
}

TEST(GltfScene, TheFilesCameraAndLightsAreTakenWhenAsked) {
  const std::string file = write_gltf();
  const auto s = scene_with(
      R"({"gltf": ")" + file + R"(", "camera": true, "lights": true, "translate": [10, 0, 0]})",
      false);
  const scene::Camera& c = s->camera;
  EXPECT_NEAR(glm::length(c.eye - glm::vec3(10, 0, 5)), 0, 1e-5f);  // placed by the entry
  EXPECT_NEAR(glm::length(glm::normalize(c.target - c.eye) - glm::vec3(0, 0, -1)), 0, 1e-6f);
  EXPECT_NEAR(c.fov_y_deg, 0.5 * 180 / 3.14159265358979, 1e-4);
  EXPECT_FLOAT_EQ(c.near_plane, 0.1f);
  EXPECT_FLOAT_EQ(c.far_plane, 50.0f);
  ASSERT_EQ(s->lights.size(), 3u);
  EXPECT_EQ(s->lights[0].type, spectral::LightType::kDirectional);
  EXPECT_NEAR(s->lights[0].direction.y, -1.0, 1e-6);
  EXPECT_DOUBLE_EQ(s->lights[0].irradiance, 3.0);
  // A warm colour: more power at 650 nm than at 450 nm, relative to D65.
  const auto lib = apps::load_library();
  const spectral::Spectrum d65 = spectral::Spectrum::table(lib->find("CIE-D65")->view());
  EXPECT_GT(s->lights[0].spectrum.at(650) / d65.at(650),
            3 * s->lights[0].spectrum.at(450) / d65.at(450));
  EXPECT_EQ(s->lights[1].type, spectral::LightType::kPoint);
  EXPECT_NEAR(s->lights[1].position.x, 11.0, 1e-6);
  EXPECT_NEAR(s->lights[1].position.z, 3.0, 1e-6);
  EXPECT_EQ(s->lights[2].type, spectral::LightType::kSpot);
  EXPECT_NEAR(s->lights[2].position.x, 10.0, 1e-6);
  EXPECT_NEAR(s->lights[2].position.y, 4.0, 1e-6);
  EXPECT_NEAR(s->lights[2].direction.y, -1.0, 1e-6);
  EXPECT_DOUBLE_EQ(s->lights[2].cos_inner, std::cos(0.2));
  EXPECT_DOUBLE_EQ(s->lights[2].cos_outer, std::cos(0.5));
  std::string notes;
  for (const std::string& n : s->notes) notes += n + "\n";
  EXPECT_NE(notes.find("light \"bulb\": its range is not applied"), std::string::npos);
  // Not taken: noted.
  const auto plain = scene_with(R"({"gltf": ")" + file + R"("})");
  std::string plain_notes;
  for (const std::string& n : plain->notes) plain_notes += n + "\n";
  EXPECT_NE(plain_notes.find("cameras (1): not taken"), std::string::npos) << plain_notes;
  EXPECT_NE(plain_notes.find("KHR_lights_punctual lights (3): not taken"), std::string::npos);
  // A scene that gives its camera cannot take the file's as well.
  try {
    scene_with(R"({"gltf": ")" + file + R"(", "camera": true})");
    FAIL() << "two cameras taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/camera: the scene gives its camera"),
              std::string::npos)
        << e.what();
  }
}

TEST(GltfScene, ASpotWhoseConesAreOutOfOrderIsAnErrorAtItsPath) {
  const struct {
    nlohmann::json cone;
    const char* where;
  } cases[] = {
      {{{"innerConeAngle", 0.6}, {"outerConeAngle", 0.5}},
       "KHR_lights_punctual.lights[2].spot.innerConeAngle: expected a number in [0, "
       "outerConeAngle)"},
      {{{"innerConeAngle", 0.1}, {"outerConeAngle", 2.0}},
       "KHR_lights_punctual.lights[2].spot.outerConeAngle: expected a number in (0, pi/2]"},
  };
  for (const auto& c : cases) {
    const std::string file = write_gltf(c.cone);
    try {
      scene_with(R"({"gltf": ")" + file + R"(", "lights": true})");
      FAIL() << "taken: " << c.cone.dump();
    } catch (const scene::SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(c.where), std::string::npos) << e.what();
    }
  }
}

TEST(GltfScene, RoughnessMapsToABlinnExponentByWaltersCorrespondence) {
  EXPECT_DOUBLE_EQ(scene::blinn_exponent_of_roughness(1.0), 1.0);   // 2 / 1 - 2 = 0, clamped
  EXPECT_DOUBLE_EQ(scene::blinn_exponent_of_roughness(0.5), 30.0);  // 2 / 0.0625 - 2
  EXPECT_DOUBLE_EQ(scene::blinn_exponent_of_roughness(0.0), 10000.0);
}

TEST(GltfScene, EachMaterialIsAnObjectMappedByTheStatedRules) {
  const std::string file = write_gltf();
  const auto s = scene_with(R"({"gltf": ")" + file + R"("})");
  ASSERT_EQ(s->objects.size(), 3u);
  ASSERT_EQ(s->materials.size(), 4u);  // paint, and the file's three
  const spectral::Material& red = s->materials[s->objects[0].material];
  EXPECT_EQ(red.model, spectral::Model::kBlinn);
  EXPECT_DOUBLE_EQ(red.shininess, 30.0);
  EXPECT_EQ(red.ks.kind, spectral::SpecularKind::kSchlick);
  EXPECT_DOUBLE_EQ(red.ks.a.at(550), 0.04);
  // k_d is the base colour times 1 - F0: its colour under D65 comes back as that sRGB.
  const auto lib = apps::load_library();
  const spectral::Observer& o = lib->observer();
  const spectral::Spectrum d65 = spectral::Spectrum::table(lib->find("CIE-D65")->view());
  spectral::Xyz got, white;
  for (uint32_t i = 0; i < o.xbar.count; ++i) {
    const double nm = o.xbar.nm[i], e = d65.at(nm), r = red.kd.at(nm);
    got.x += r * e * o.xbar.value[i], got.y += r * e * o.ybar.value[i];
    got.z += r * e * o.zbar.value[i];
    white.x += e * o.xbar.value[i], white.y += e * o.ybar.value[i];
    white.z += e * o.zbar.value[i];
  }
  got = {got.x / white.y, got.y / white.y, got.z / white.y};
  white = {white.x / white.y, 1, white.z / white.y};
  const spectral::Xyz want = spectral::rgb_from_xyz(spectral::kSrgb).inverse() *
                             spectral::Xyz{0.8 * 0.96, 0.1 * 0.96, 0.05 * 0.96};
  EXPECT_LT(platform::delta_e2000(want, got, white), 0.01);
  // Gold's colour picks gold; Copper's extras name copper.
  const spectral::Material& gold = s->materials[s->objects[1].material];
  EXPECT_EQ(gold.ks.kind, spectral::SpecularKind::kConductor);
  EXPECT_DOUBLE_EQ(gold.kd.at(550), 0.0);
  const platform::MetalConstants* au = lib->metal("Au");
  EXPECT_DOUBLE_EQ(gold.ks.a.at(600), spectral::Spectrum::table(au->n.view()).at(600));
  const spectral::Material& copper = s->materials[s->objects[2].material];
  const platform::MetalConstants* cu = lib->metal("Cu");
  EXPECT_DOUBLE_EQ(copper.ks.b.at(600), spectral::Spectrum::table(cu->k.view()).at(600));
  std::string notes;
  for (const std::string& n : s->notes) notes += n + "\n";
  EXPECT_NE(notes.find("material \"Red\": double-sided"), std::string::npos) << notes;
  EXPECT_EQ(notes.find("material \"Copper\": alpha"), std::string::npos) << notes;  // alpha 1
  // "Hidden" masks every pixel out (alpha 0.2 below the cutoff 0.5): no object.
  EXPECT_NE(notes.find("material \"Hidden\": its alpha is below its MASK cutoff: not drawn"),
            std::string::npos)
      << notes;
}

TEST(GltfScene, AMaterialIsReplacedByNameWithTheScenesOwn) {
  const std::string file = write_gltf();
  const auto s = scene_with(R"({"gltf": ")" + file + R"(", "materials": {"Gold": "paint"}})");
  ASSERT_EQ(s->objects.size(), 3u);
  EXPECT_EQ(s->material_names[s->objects[1].material], "paint");
  EXPECT_NE(s->material_names[s->objects[0].material], "paint");
  try {
    scene_with(R"({"gltf": ")" + file + R"(", "materials": {"Glod": "paint"}})");
    FAIL() << "a glTF material name the file does not draw was taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/materials/Glod: " + file +
                                         " draws no material \"Glod\" (did you mean \"Gold\"?)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
