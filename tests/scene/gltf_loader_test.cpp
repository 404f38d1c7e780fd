// glTF 2.0 meshes (scene/gltf_loader.h) against independent truths: the bounds the files' own
// accessors state, assimp's reading of the same file, transforms worked by hand, the winding
// rules of strips, fans and mirrors; and assimp's malformed test models refused with the place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <glm/geometric.hpp>

#include "scene/gltf_loader.h"
#include "scene/mesh_loader.h"
#include "scene/scene_error.h"
#include "tests/support/base64.h"

namespace {

using spectrast::geometry::Mesh;
using spectrast::scene::GltfMesh;
using spectrast::scene::JsonReader;
using spectrast::scene::load_gltf;
using spectrast::scene::load_gltf_bytes;

const std::string kSamples = SPECTRAST_SOURCE "/tests/scene/gltf/";
const std::string kAssimp = "/usr/share/assimp/models/glTF2/";

using spectrast::test::base64;

// A one-primitive glTF: `positions` (and `normals` unless empty) as float VEC3 in one embedded
// buffer, drawn in `mode` without indices, the mesh's node under a parent: both given as glTF
// node JSON (their "mesh" and "children" are set here).
std::string one_primitive(const std::vector<glm::vec3>& positions,
                          const std::vector<glm::vec3>& normals, int mode,
                          nlohmann::json parent = nlohmann::json::object(),
                          nlohmann::json child = nlohmann::json::object(),
                          nlohmann::json extra = nlohmann::json::object()) {
  std::string bin(reinterpret_cast<const char*>(positions.data()), positions.size() * 12);
  bin.append(reinterpret_cast<const char*>(normals.data()), normals.size() * 12);
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers",
       {{{"byteLength", bin.size()},
         {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 12}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", positions.size()},
         {"type", "VEC3"}}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
  };
  nlohmann::json attributes = {{"POSITION", 0}};
  if (!normals.empty()) {
    j["bufferViews"].push_back({{"buffer", 0},
                                {"byteOffset", positions.size() * 12},
                                {"byteLength", normals.size() * 12}});
    j["accessors"].push_back(
        {{"bufferView", 1}, {"componentType", 5126}, {"count", normals.size()}, {"type", "VEC3"}});
    attributes["NORMAL"] = 1;
  }
  j["meshes"] = {{{"primitives", {{{"attributes", attributes}, {"mode", mode}}}}}};
  parent["children"] = {1};
  child["mesh"] = 0;
  j["nodes"] = {parent, child};
  for (auto& [k, v] : extra.items()) j[k] = v;
  return j.dump();
}

GltfMesh from_text(const std::string& text) {
  const JsonReader r("test.json");
  return load_gltf_bytes(text, "test.gltf", "/objects/0/mesh/gltf", r);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const spectrast::scene::SceneError& e) {
    return e.what();
  }
  return "";
}

struct Bounds {
  glm::vec3 lo{1e30f}, hi{-1e30f};
};
Bounds bounds(const Mesh& m) {
  Bounds b;
  for (const glm::vec3& p : m.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
  return b;
}

double area(const Mesh& m) {
  double a = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 p(m.positions[m.indices[i]]), q(m.positions[m.indices[i + 1]]),
        s(m.positions[m.indices[i + 2]]);
    a += 0.5 * glm::length(glm::cross(q - p, s - p));
  }
  return a;
}

// Every triangle's front (counter-clockwise) on the side its vertices' normals point to.
void expect_fronts_follow_normals(const Mesh& m) {
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                    c = m.positions[m.indices[i + 2]];
    const glm::vec3 n = m.normals[m.indices[i]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), n), 0.0f) << "triangle " << i / 3;
  }
}

TEST(Gltf, TheSamplesMeshesLieInTheBoundsTheirAccessorsState) {
  for (const std::string name : {"BoxVertexColors.gltf", "TextureCoordinateTest.gltf"}) {
    const JsonReader r("test.json");
    const GltfMesh g = load_gltf(kSamples + name, "/objects/0/mesh/gltf", r);
    std::ifstream in(kSamples + name);
    const nlohmann::json j = nlohmann::json::parse(in);
    Bounds want;
    size_t triangles = 0;
    for (const auto& mesh : j["meshes"]) {
      for (const auto& p : mesh["primitives"]) {
        const auto& a = j["accessors"][p["attributes"]["POSITION"].get<size_t>()];
        for (int k = 0; k < 3; ++k) {
          want.lo[k] = std::min(want.lo[k], a["min"][k].get<float>());
          want.hi[k] = std::max(want.hi[k], a["max"][k].get<float>());
        }
        triangles += j["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>() / 3;
      }
    }
    EXPECT_EQ(g.mesh.triangle_count(), triangles) << name;
    const Bounds got = bounds(g.mesh);
    for (int k = 0; k < 3; ++k) {
      EXPECT_FLOAT_EQ(got.lo[k], want.lo[k]) << name << " axis " << k;
      EXPECT_FLOAT_EQ(got.hi[k], want.hi[k]) << name << " axis " << k;
    }
    for (const glm::vec3& n : g.mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_TRUE(g.notes.empty()) << g.notes.front();
  }
}

// assimp (an independent glTF reader) exports the same file as OBJ; our reader of that OBJ and
// our glTF reader must see the same surface.
TEST(Gltf, TheEngineIsTheSurfaceAssimpReads) {
  const std::string glb = kAssimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (!std::filesystem::exists(glb) || std::system("command -v assimp > /dev/null") != 0)
    GTEST_SKIP() << "needs assimp-utils and assimp-testmodels (scripts/bootstrap.sh --all)";
  const std::string obj = testing::TempDir() + "engine.obj";
  ASSERT_EQ(std::system(("assimp export " + glb + " " + obj + " > /dev/null").c_str()), 0);
  const JsonReader r("test.json");
  const Mesh ours = load_gltf(glb, "/objects/0/mesh/gltf", r).mesh;
  const Mesh theirs = spectrast::scene::load_obj(obj, "/objects/0/mesh/obj", r);
  EXPECT_EQ(ours.triangle_count(), 121496u);
  EXPECT_EQ(ours.triangle_count(), theirs.triangle_count());
  const Bounds a = bounds(ours), b = bounds(theirs);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.lo[k], b.lo[k], 1e-3f) << k;  // assimp writes 6 significant digits
    EXPECT_NEAR(a.hi[k], b.hi[k], 1e-3f) << k;
  }
  EXPECT_NEAR(area(ours) / area(theirs), 1.0, 1e-5);
}

TEST(Gltf, NodeTransformsComposeParentFirst) {
  // The child turns a quarter about z and doubles; the parent moves it 1 along x.
  const double h = std::sqrt(0.5);
  const GltfMesh g = from_text(one_primitive({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}, 4,
                                             {{"translation", {1, 0, 0}}},
                                             {{"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}}));
  ASSERT_EQ(g.mesh.triangle_count(), 1u);
  const glm::vec3 want[3] = {{1, 2, 0}, {-1, 0, 0}, {1, 0, 2}};
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 p = g.mesh.positions[g.mesh.indices[k]];
    EXPECT_NEAR(glm::length(p - want[k]), 0.0f, 1e-6f) << k;
  }
  // No normals in the file: flat ones, the face's.
  EXPECT_NEAR(glm::length(g.mesh.normals[0] - glm::normalize(glm::vec3(-1, 1, 1))), 0, 1e-6f);
}

TEST(Gltf, StripsFansAndMirrorsKeepCounterClockwiseFronts) {
  const std::vector<glm::vec3> strip = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
  const std::vector<glm::vec3> fan = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0.5f, 0}};
  const std::vector<glm::vec3> up(5, glm::vec3(0, 0, 1));
  for (const nlohmann::json& parent :
       {nlohmann::json::object(), nlohmann::json{{"scale", {-1, 1, 1}}},
        nlohmann::json{{"matrix", {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}}) {
    const GltfMesh s = from_text(one_primitive(strip, up, 5, parent));
    EXPECT_EQ(s.mesh.triangle_count(), 3u) << parent;
    expect_fronts_follow_normals(s.mesh);
    const GltfMesh f = from_text(one_primitive(fan, up, 6, parent));
    EXPECT_EQ(f.mesh.triangle_count(), 3u) << parent;
    expect_fronts_follow_normals(f.mesh);
    const GltfMesh flat = from_text(one_primitive(strip, {}, 5, parent));
    expect_fronts_follow_normals(flat.mesh);
  }
}

TEST(Gltf, WhatAMeshDoesNotDrawIsNoted) {
  const std::vector<glm::vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const GltfMesh lines = from_text(
      one_primitive(tri, {}, 4, {}, {}, {{"extensionsUsed", {"KHR_materials_clearcoat"}}}));
  ASSERT_EQ(lines.notes.size(), 1u);
  EXPECT_NE(lines.notes[0].find("extension KHR_materials_clearcoat: not used"), std::string::npos);
  const std::vector<glm::vec3> bad_normals(3, glm::vec3(0));
  const GltfMesh flat = from_text(one_primitive(tri, bad_normals, 4));
  ASSERT_EQ(flat.notes.size(), 1u);
  EXPECT_NE(flat.notes[0].find("flat normals"), std::string::npos);
  EXPECT_EQ(flat.mesh.normals[0], glm::vec3(0, 0, 1));
  const JsonReader r("test.json");
  const struct {
    const char* file;
    const char* note;
  } cases[] = {
      {"simple_skin/simple_skin.gltf", "skins (1): the meshes are drawn in bind pose"},
      {"simple_skin/simple_skin.gltf", "animations (1): not played"},
      {"glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
       "morph targets: the base shape is drawn"},
  };
  for (const auto& c : cases) {
    if (!std::filesystem::exists(kAssimp + c.file)) GTEST_SKIP() << "needs assimp-testmodels";
    const GltfMesh g = load_gltf(kAssimp + c.file, "/objects/0/mesh/gltf", r);
    std::string all;
    for (const std::string& n : g.notes) all += n + "\n";
    EXPECT_NE(all.find(c.note), std::string::npos) << c.file << ":\n" << all;
  }
}

TEST(Gltf, CamerasAreReadAndNotedWhenNotTaken) {
  const std::string file = kAssimp + "cameras/Cameras.gltf";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "needs assimp-testmodels";
  const JsonReader r("test.json");
  const GltfMesh g = load_gltf(file, "/objects/0/mesh/gltf", r);
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  size_t perspective = 0;  // camera nodes of a perspective camera
  for (const auto& n : j["nodes"])
    if (n.contains("camera") && j["cameras"][n["camera"].get<size_t>()]["type"] == "perspective")
      ++perspective;
  ASSERT_GT(perspective, 0u);
  EXPECT_EQ(g.cameras.size(), perspective);
  for (const auto& c : g.cameras) {
    EXPECT_NEAR(glm::length(c.forward), 1.0, 1e-9);
    EXPECT_GT(c.yfov_rad, 0);
  }
  std::vector<std::string> notes;
  spectrast::scene::note_untaken(g, file, false, false, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cameras (" + std::to_string(perspective) + "): not taken"),
            std::string::npos);
}

TEST(Gltf, MalformedFilesAreRefusedWithTheFileAndThePlace) {
  const std::vector<glm::vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_NE(error_of([&] {
              from_text(one_primitive(tri, {}, 4, {}, {},
                                      {{"extensionsRequired", {"KHR_draco_mesh_compression"}},
                                       {"extensionsUsed", {"KHR_draco_mesh_compression"}}}));
            }).find("requires KHR_draco_mesh_compression, which is not supported"),
            std::string::npos);
  const std::string two = error_of([&] {
    from_text(one_primitive({{0, 0, 0}, {1, 0, 0}}, {}, 4));
  });
  EXPECT_NE(two.find("test.json: /objects/0/mesh/gltf: test.gltf: meshes[0].primitives[0]: 2 "
                     "corners for triangles"),
            std::string::npos)
      << two;
  EXPECT_NE(error_of([&] {
              from_text("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{]}");
            }).find("cannot read glTF file test.gltf"),
            std::string::npos);
  const JsonReader r("test.json");
  const struct {
    const char* file;
    const char* error;
  } cases[] = {
      {"IndexOutOfRange/IndexOutOfRange.gltf",
       "meshes[0].primitives[0].indices: index 255 (element 0) past the primitive's 24 vertices"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "past the primitive's 24 vertices"},
      {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
      {"RecursiveNodes/RecursiveNodes.gltf", "nodes[0]: a cycle"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
       "meshes[0].primitives[0].attributes.POSITION: element 0 is not finite"},
      {"wrongTypes/badArray.gltf", "meshes[0]: expected primitives"},
      {"IncorrectVertexArrays/Cube.gltf", "meshes[1].primitives[0]: 35 corners for triangles"},
      {"TestNoRootNode/SceneWithoutNodes.gltf", "no triangles to draw"},
  };
  for (const auto& c : cases) {
    if (!std::filesystem::exists(kAssimp + c.file)) GTEST_SKIP() << "needs assimp-testmodels";
    const std::string e = error_of([&] { load_gltf(kAssimp + c.file, "/objects/0/mesh/gltf", r); });
    EXPECT_NE(e.find(c.error), std::string::npos) << c.file << ": " << e;
    EXPECT_NE(e.find(c.file), std::string::npos) << e;
  }
}

TEST(Gltf, FromBytesABufferInAnotherFileIsRefused) {
  std::ifstream in(kAssimp + "IndexOutOfRange/IndexOutOfRange.gltf");
  if (!in) GTEST_SKIP() << "needs assimp-testmodels";
  std::stringstream text;
  text << in.rdbuf();
  // Even where the file lies beside it: no file system from bytes.
  const std::string e = error_of([&] { from_text(text.str()); });
  EXPECT_NE(e.find("cannot read glTF file test.gltf: File not found : IndexOutOfRange.bin"),
            std::string::npos)
      << e;
}

}  // namespace
