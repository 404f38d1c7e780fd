#include <gtest/gtest.h>

#include "scene/mesh_loader.h"
#include "scene/scene.h"

namespace {

using spectrast::scene::JsonReader;
using spectrast::scene::load_obj_text;

// A unit square in z = 0 as two triangles that share the diagonal's two corners.
constexpr const char* kSquare = R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vn 0 0 1
)";

TEST(ObjLoader, CornersNamingTheSamePositionAndNormalAreOneVertex) {
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n",
                               "square.obj", "/objects/0/mesh/obj", r);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.normals.size(), 4u);
  // The second face's first two corners are the first face's first and third.
  EXPECT_EQ(m.indices[3], m.indices[0]);
  EXPECT_EQ(m.indices[4], m.indices[2]);
  for (uint32_t i : m.indices) EXPECT_LT(i, 4u);
  EXPECT_EQ(m.positions[m.indices[5]], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.normals[m.indices[5]], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, APositionWithTwoNormalsIsTwoVertices) {
  const JsonReader r("test.json");
  const auto m =
      load_obj_text(std::string(kSquare) + "vn 0 0 -1\nf 1//1 2//1 3//1\nf 1//2 3//2 4//2\n",
                    "square.obj", "/objects/0/mesh/obj", r);
  EXPECT_EQ(m.positions.size(), 6u);  // corners 1 and 3 with either normal, 2 and 4
  EXPECT_EQ(m.positions[m.indices[3]], m.positions[m.indices[0]]);
  EXPECT_NE(m.indices[3], m.indices[0]);
}

TEST(ObjLoader, FacesWithoutNormalsAreFlatWithACornerEach) {
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "f 1 2 3\nf 1 3 4\n", "square.obj",
                               "/objects/0/mesh/obj", r);
  EXPECT_EQ(m.positions.size(), 6u);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(ObjLoader, AFaceNamingAMissingVertexIsAnError) {
  const JsonReader r("test.json");
  EXPECT_THROW(load_obj_text(std::string(kSquare) + "f 1//1 2//1 9//1\n", "square.obj",
                             "/objects/0/mesh/obj", r),
               spectrast::scene::SceneError);
}

}  // namespace
