// An OBJ entry without a "material" takes its MTL materials (scene/obj_materials.h's rules).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "apps/cli_common.h"
#include "platform/png_writer.h"
#include "scene/mesh_loader.h"
#include "scene/scene.h"
#include "scene/scene_error.h"

namespace spectrast::test {
namespace {

const platform::SpectralLibrary& lib() {
  static auto l = apps::load_library();
  return *l;
}

// Two squares side by side, one per usemtl material; `mtl` is the MTL's text (none: no file).
std::string write_obj(const std::string& name, const std::string& mtl, bool leading_face) {
  const std::string dir = testing::TempDir();
  std::ofstream obj(dir + name + ".obj");
  obj << "mtllib " << name << ".mtl\n"
      << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nvn 0 0 1\n";
  if (leading_face) obj << "f 1//1 2//1 3//1\n";
  obj << "usemtl red\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
      << "usemtl glossy\nf 2//1 5//1 6//1\nf 2//1 6//1 3//1\n";
  if (!mtl.empty()) std::ofstream(dir + name + ".mtl") << mtl;
  EXPECT_EQ(platform::write_png_rgb8(dir + "glossy.png", 2, 1, {200, 200, 200, 50, 50, 50}), "");
  return dir + name + ".obj";
}

constexpr const char* kMtl =
    "newmtl red\nKd 0.8 0.1 0.1\nKs 0 0 0\nNs 0\n"
    "newmtl glossy\nKd 0.1 0.2 0.7\nKs 0.25 0.25 0.25\nNs 50\nmap_Kd glossy.png\n";

std::unique_ptr<scene::Scene> scene_with(const std::string& object) {
  const std::string text =
      R"({"lights": [{"direction": [0, 0, -1]}], "materials": {"m": {"kd": 0.5}},
      "objects": [)" +
      object + "]}";
  return scene::parse_scene(text, testing::TempDir() + "scene.json", lib());
}

TEST(ObjMtl, EachUsemtlMaterialIsAnObjectWithItsMaterial) {
  const std::string file = write_obj("two", kMtl, false);
  const auto s = scene_with(R"({"mesh": {"obj": ")" + file + R"("}})");
  ASSERT_EQ(s->objects.size(), 2u);
  ASSERT_EQ(s->materials.size(), 3u);  // the scene's m and the file's two
  EXPECT_EQ(s->objects[0].mesh.triangle_count(), 2u);
  EXPECT_EQ(s->objects[0].mesh.positions.size(), 4u);  // only the vertices its faces use
  EXPECT_EQ(s->material_names[s->objects[0].material], file + "#red");
  const spectral::Material& red = s->materials[s->objects[0].material];
  const spectral::Material& glossy = s->materials[s->objects[1].material];
  // Kd uplifted: red reflects more at 650 nm than at 450 nm, the blue the other way.
  EXPECT_GT(red.kd.at(650), 3 * red.kd.at(450));
  EXPECT_GT(glossy.kd.at(450), 2 * glossy.kd.at(650));
  EXPECT_EQ(red.model, spectral::Model::kPhong);
  EXPECT_EQ(red.ks.kind, spectral::SpecularKind::kNone);  // Ks black
  EXPECT_DOUBLE_EQ(red.shininess, 1.0);                   // Ns 0 clamped to 1
  EXPECT_EQ(glossy.ks.kind, spectral::SpecularKind::kConstant);
  EXPECT_NEAR(glossy.ks.a.at(550), 0.25, 0.02);  // a grey Ks stays grey
  EXPECT_DOUBLE_EQ(glossy.shininess, 50.0);
  // map_Kd is k_d, times Kd; red has none.
  EXPECT_EQ(red.kd_texture, nullptr);
  ASSERT_NE(glossy.kd_texture, nullptr);
  EXPECT_EQ(glossy.kd_texture->shape.level[0].width, 2u);
  EXPECT_EQ(glossy.kd_texture->shape.level_count, 2);
  // Given a material, the entry draws every face with it, MTL or not.
  const auto one = scene_with(R"({"mesh": {"obj": ")" + file + R"("}, "material": "m"})");
  ASSERT_EQ(one->objects.size(), 1u);
  EXPECT_EQ(one->objects[0].mesh.triangle_count(), 4u);
  EXPECT_EQ(one->materials.size(), 1u);
}

TEST(ObjMtl, FacesWithoutAMaterialOrAMissingMtlAreErrorsAtTheEntry) {
  const std::string leading = write_obj("leading", kMtl, true);
  try {
    scene_with(R"({"mesh": {"obj": ")" + leading + R"("}})");
    FAIL() << "faces without usemtl taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/material: " + leading +
                                         ": faces without a usemtl material"),
              std::string::npos)
        << e.what();
  }
  const std::string lost = write_obj("lost", "", false);
  try {
    scene_with(R"({"mesh": {"obj": ")" + lost + R"("}})");
    FAIL() << "a missing MTL taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/mesh/obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lost.mtl"), std::string::npos) << e.what();
  }
}

TEST(ObjMtl, TextureCoordinatesAreSharedPerCornerAndTurnedToGltfsV) {
  const std::string dir = testing::TempDir();
  // Two triangles of a square: the shared diagonal's corners have the same vt, so 4 vertices;
  // a fifth corner repeats position 1 with another vt, a vertex of its own.
  std::ofstream(dir + "uv.obj")
      << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.25\n"
         "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\nf 1/5/1 3/3/1 4/4/1\n";
  const scene::JsonReader reader("scene.json");
  const geometry::Mesh m = scene::load_obj(dir + "uv.obj", "/objects/0/mesh/obj", reader);
  ASSERT_EQ(m.positions.size(), 5u);
  ASSERT_EQ(m.uvs.size(), 5u);
  EXPECT_EQ(m.uvs[m.indices[0]], glm::vec2(0, 1));  // OBJ's v = 0 is the image's bottom
  EXPECT_EQ(m.uvs[m.indices[2]], glm::vec2(1, 0));
  EXPECT_EQ(m.uvs[m.indices[6]], glm::vec2(0.5f, 0.75f));
  // A vt index past the file's is an error at the entry.
  std::ofstream(dir + "bad-uv.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/2 3/1\n";
  try {
    scene::load_obj(dir + "bad-uv.obj", "/objects/0/mesh/obj", reader);
    ADD_FAILURE() << "took a texture coordinate that does not exist";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("texture coordinate 2, which does not exist"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spectrast::test
