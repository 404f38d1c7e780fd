#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include "geometry/mesh.h"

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

TEST(ObjLoader, ACoplanarFanWithoutNormalsSharesItsCornersWithTheFaceNormal) {
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "f 1 2 3\nf 1 3 4\n", "square.obj",
                               "/objects/0/mesh/obj", r);
  EXPECT_EQ(m.positions.size(), 4u);  // the diagonal's corners sum the same two faces
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

// A unit cube without normals: eight positions, six faces of two triangles, outward.
std::string cube_without_normals() {
  std::string s = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  for (const char* f : {"1 4 3 2", "5 6 7 8", "1 2 6 5", "2 3 7 6", "3 4 8 7", "4 1 5 8"})
    s += std::string("f ") + f + "\n";
  return s;
}

TEST(ObjLoader, ACubeWithoutNormalsKeepsItsEdgesSharp) {
  // Its faces meet at 90 degrees, past the 30-degree crease: every corner has its face's normal,
  // and each of the eight positions is three vertices (one a face meeting there).
  const JsonReader r("test.json");
  const auto m = load_obj_text(cube_without_normals(), "cube.obj", "/objects/0/mesh/obj", r);
  ASSERT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);
  for (uint32_t t = 0; t < 12; ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[3 * t + k]], face);
  }
}

// Two triangles hinged along the y axis, their normals `degrees` apart: +z and (-sin, 0, cos).
std::string hinge(double degrees) {
  const double t = degrees * 3.14159265358979 / 180;
  char fourth[64];
  std::snprintf(fourth, sizeof fourth, "v %.9f 0 %.9f\n", std::cos(t), std::sin(t));
  return std::string("v 0 0 0\nv 0 1 0\nv -1 0 0\n") + fourth + "f 1 2 3\nf 1 4 2\n";
}

TEST(ObjLoader, TheCreaseAngleDecidesWhetherTwoFacesShareTheirEdge) {
  const JsonReader r("test.json");
  const auto smooth = load_obj_text(hinge(29), "hinge.obj", "/objects/0/mesh/obj", r);
  EXPECT_EQ(smooth.positions.size(), 4u);  // the hinge's two corners shared, with the mean
  const glm::vec3 mean =
      glm::normalize(glm::vec3(-std::sin(0.5061455f), 0, 1 + std::cos(0.5061455f)));
  EXPECT_NEAR(glm::dot(smooth.normals[smooth.indices[0]], mean), 1.0f, 1e-5f);
  const auto sharp = load_obj_text(hinge(31), "hinge.obj", "/objects/0/mesh/obj", r);
  EXPECT_EQ(sharp.positions.size(), 6u);
  EXPECT_EQ(sharp.normals[sharp.indices[0]], glm::vec3(0, 0, 1));
}

// A UV sphere's triangles written as OBJ positions and faces only.
std::string sphere_without_normals(const spectrast::geometry::Mesh& sphere) {
  std::string s;
  char line[96];
  for (const glm::vec3& p : sphere.positions) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    s += line;
  }
  for (size_t i = 0; i < sphere.indices.size(); i += 3) {
    std::snprintf(line, sizeof line, "f %u %u %u\n", sphere.indices[i] + 1,
                  sphere.indices[i + 1] + 1, sphere.indices[i + 2] + 1);
    s += line;
  }
  return s;
}

TEST(ObjLoader, ASphereWithoutNormalsIsSmoothAndIndexedLikeTheGeneratedOne) {
  // The sphere's true normal at a vertex is its position over the radius; the area-weighted mean
  // of the faces around it is within a fraction of the angle between neighbouring vertices
  // (2 pi / 48 here), and it gets one vertex a position, as the generated mesh has.
  const auto sphere = spectrast::geometry::uv_sphere(1.0f, 48, 24);
  const JsonReader r("test.json");
  const auto m =
      load_obj_text(sphere_without_normals(sphere), "sphere.obj", "/objects/0/mesh/obj", r);
  EXPECT_EQ(m.triangle_count(), sphere.triangle_count());
  EXPECT_EQ(m.positions.size(), sphere.positions.size());
  float worst = 1;
  for (size_t v = 0; v < m.positions.size(); ++v)
    worst = std::min(worst, glm::dot(m.normals[v], glm::normalize(m.positions[v])));
  EXPECT_GT(worst, std::cos(0.2f * 2 * 3.14159265f / 48));
}

TEST(ObjLoader, OneFaceWithoutNormalsLeavesTheFilesNormalsElsewhere) {
  // The first face names normals (not the face's own, on purpose), the second none: the first
  // keeps them, the second takes the crease rule (the two faces are coplanar: +z).
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "vn 0 1 0\nf 1//2 2//2 3//2\nf 1 3 4\n",
                               "square.obj", "/objects/0/mesh/obj", r);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[k]], glm::vec3(0, 1, 0));
  for (int k = 3; k < 6; ++k) EXPECT_EQ(m.normals[m.indices[k]], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, AFileNormalThatIsNotADirectionIsReplaced) {
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "vn 0 0 0\nf 1//2 2//2 3//2\n", "square.obj",
                               "/objects/0/mesh/obj", r);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(ObjLoader, FileNormalsAreMadeUnit) {
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "vn 0 0 4\nf 1//2 2//2 3//2\n", "square.obj",
                               "/objects/0/mesh/obj", r);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(ObjLoader, AFileNormalTooShortToSquareInFloatIsStillADirection) {
  // 1e-30 squared underflows a float; normalised in double it is the x axis.
  const JsonReader r("test.json");
  const auto m = load_obj_text(std::string(kSquare) + "vn 1e-30 0 0\nf 1//2 2//2 3//2\n",
                               "square.obj", "/objects/0/mesh/obj", r);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(1, 0, 0));
}

TEST(ObjLoader, AFaceNamingAMissingNormalIsAnError) {
  const JsonReader r("test.json");
  try {
    load_obj_text(std::string(kSquare) + "f 1//1 2//1 3//7\n", "square.obj", "/objects/0/mesh/obj",
                  r);
    FAIL() << "no error";
  } catch (const spectrast::scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("square.obj: a face refers to normal 7, which does not "
                                         "exist (the file has 1)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ObjLoader, AFaceNamingAMissingVertexIsAnError) {
  const JsonReader r("test.json");
  EXPECT_THROW(load_obj_text(std::string(kSquare) + "f 1//1 2//1 9//1\n", "square.obj",
                             "/objects/0/mesh/obj", r),
               spectrast::scene::SceneError);
}

}  // namespace
