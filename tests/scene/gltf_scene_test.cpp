// A glTF file taken whole by a scene (objects: [{"gltf": FILE}]): one object per glTF material,
// each material mapped by gltf_materials.h's stated rules or replaced by name with a scene one.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/cli_common.h"
#include "platform/color_difference.h"
#include "scene/gltf_materials.h"
#include "scene/scene.h"
#include "scene/scene_error.h"

namespace {

using namespace spectrast;

// Two primitives (the same triangle, facing +z) with materials "Red" (a dielectric) and "Gold"
// (metallic, gold's colour), and a third with "Copper" (metallic, its metal named in extras).
std::string write_gltf() {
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
         {"extras", {{"spectrast_metal", "Cu"}}}}}},
      {"meshes", {{{"primitives", {prim(0), prim(1), prim(2)}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
  };
  const std::string path = testing::TempDir() + "materials.gltf";
  std::ofstream(path) << j.dump();
  return path;
}

std::unique_ptr<scene::Scene> scene_with(const std::string& object) {
  static const auto lib = apps::load_library();
  const std::string text = R"({
    "camera": {"type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1], "spectrum": "CIE-D65"}],
    "materials": {"paint": {"model": "lambert", "kd": 0.5}},
    "objects": [)" + object +
                           "]}";
  return scene::parse_scene(text, "test.json", *lib);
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
  EXPECT_NE(notes.find("material \"Copper\": alpha mode MASK: drawn opaque"), std::string::npos);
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
