// Cluster back-face culling (raster/cluster_cull.h) must not change a frame: every triangle of a
// skipped cluster is one the rasterizer itself culls, and submit_clip_clusters gives
// submit_clip's hits and statistics, on meshes and views chosen to be hard (sub-pixel triangles,
// slivers, clusters at the silhouette, every cull mode and winding).
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/vertex_stage.h"
#include "raster/cluster_cull.h"
#include "tests/raster/harness.h"

namespace spectrast {
namespace {

using raster::ClusterBounds;
using raster::ClusterView;

struct View {
  glm::vec3 eye;
  float fov_y_deg;
  int32_t width, height;
  raster::CullMode cull = raster::CullMode::kBack;
  raster::FrontFace front = raster::FrontFace::kCounterClockwise;
};

struct Prepared {
  raster::RasterConfig config;
  std::vector<raster::ClipVertex> clip;
  std::vector<ClusterBounds> clusters;
  ClusterView view;
};

// The clip vertices as the renderer makes them (float matrix, float products) and the bounds of
// every run of `per_cluster` triangles.
Prepared prepare(const geometry::Mesh& mesh, const View& v, uint32_t per_cluster) {
  Prepared p;
  p.config = test::counting_config(v.width, v.height, 1);
  p.config.cull = v.cull;
  p.config.front_face = v.front;
  const glm::mat4 vp =
      glm::perspective(glm::radians(v.fov_y_deg), float(v.width) / float(v.height), 0.05f, 200.0f) *
      glm::lookAt(v.eye, glm::vec3(0.1f, -0.05f, 0.02f), glm::vec3(0, 1, 0));
  geometry::to_clip(mesh.positions, vp, p.clip);
  float m[4][4];
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[row][col] = vp[col][row];
  p.view = raster::cluster_view(m, p.config);
  const auto* xyz = reinterpret_cast<const float(*)[3]>(mesh.positions.data());
  for (uint32_t first = 0; first < mesh.triangle_count(); first += per_cluster) {
    const uint32_t n = std::min(per_cluster, mesh.triangle_count() - first);
    p.clusters.push_back(raster::cluster_bounds(xyz, mesh.indices.data(), first, n));
  }
  return p;
}

void expect_same_stats(const raster::FrameStats& a, const raster::FrameStats& b) {
  EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a))
      << "drawn " << a.drawn << "/" << b.drawn << " culled " << a.culled << "/" << b.culled
      << " degenerate " << a.degenerate << "/" << b.degenerate << " outside " << a.outside << "/"
      << b.outside << " clipped " << a.clipped << "/" << b.clipped;
}

// Triangles [first, first + n) submitted alone, with only the vertices they use (each vertex's
// snapped position depends on it alone): the rasterizer's own statistics for them.
raster::FrameStats submit_alone(test::TestRasterizer& r, const geometry::Mesh& mesh,
                                const Prepared& p, uint32_t first, uint32_t n) {
  std::vector<raster::ClipVertex> clip;
  std::vector<uint32_t> indices;
  for (uint32_t i = 3 * first; i < 3 * (first + n); ++i) {
    indices.push_back(uint32_t(clip.size()));
    clip.push_back(p.clip[mesh.indices[i]]);
  }
  r.rasterizer().begin_frame();
  r.rasterizer().submit_clip(clip.data(), uint32_t(clip.size()), indices.data(), n, first);
  return r.stats();
}

// Triangles of the skipped clusters; and checks each skipped cluster alone: the rasterizer must
// cull every one of its triangles.
uint32_t check_skipped(const geometry::Mesh& mesh, const Prepared& p, uint32_t per_cluster) {
  test::TestRasterizer alone(p.config);
  uint32_t skipped = 0;
  for (size_t c = 0; c < p.clusters.size(); ++c) {
    if (!raster::cluster_never_drawn(p.clusters[c], p.view)) continue;
    const uint32_t first = uint32_t(c) * per_cluster;
    const uint32_t n = std::min(per_cluster, mesh.triangle_count() - first);
    EXPECT_EQ(n, submit_alone(alone, mesh, p, first, n).culled)
        << "cluster " << c << " has a triangle that is drawn";
    skipped += n;
  }
  return skipped;
}

// Both submissions of the whole mesh: the same hits and statistics. Returns the skipped share of
// the triangles the rasterizer culls.
double expect_same_frame(const geometry::Mesh& mesh, const View& v, uint32_t per_cluster) {
  const Prepared p = prepare(mesh, v, per_cluster);
  const uint32_t skipped = check_skipped(mesh, p, per_cluster);
  test::TestRasterizer plain(p.config), clustered(p.config);
  const test::Hits a = plain.count_clip(p.clip, mesh.indices);
  clustered.rasterizer().begin_frame();
  clustered.rasterizer().submit_clip_clusters(p.clip.data(), uint32_t(p.clip.size()),
                                              mesh.indices.data(), mesh.triangle_count(),
                                              p.clusters.data(), per_cluster, p.view);
  const test::Hits b = clustered.count();
  expect_same_stats(plain.stats(), clustered.stats());
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.prims, b.prims);
  return plain.stats().culled == 0 ? 0 : double(skipped) / plain.stats().culled;
}

TEST(ClusterCull, BudgetSphereSkipsMostOfItsBackFaces) {
  const geometry::Mesh sphere = geometry::uv_sphere_with_triangles(1.0f, 20000);
  const double share = expect_same_frame(sphere, {{0, 0, 3.2f}, 40, 320, 240}, 16);
  EXPECT_GT(share, 0.7) << "the test should skip most of a sphere's back faces";
}

TEST(ClusterCull, SameFrameFromRandomViewsOfSphereAndTorus) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1, 1), dist(1.3f, 60), fov(10, 100);
  const geometry::Mesh meshes[] = {geometry::uv_sphere(1.0f, 48, 24),
                                   geometry::torus(1.0f, 0.35f, 64, 24),
                                   geometry::uv_sphere_with_triangles(1.0f, 20000)};
  const int32_t sizes[][2] = {{16, 12}, {64, 48}, {320, 240}, {1920, 1080}};
  double skipped = 0;
  int views = 0;
  for (int i = 0; i < 48; ++i) {
    glm::vec3 dir(unit(rng), unit(rng), unit(rng));
    if (glm::length(dir) < 0.1f) dir = {0, 0, 1};
    View v{glm::normalize(dir) * dist(rng), fov(rng), sizes[i % 4][0], sizes[i % 4][1]};
    v.cull = i % 3 == 2 ? raster::CullMode::kFront : raster::CullMode::kBack;
    v.front = i % 2 ? raster::FrontFace::kClockwise : raster::FrontFace::kCounterClockwise;
    SCOPED_TRACE(::testing::Message() << "view " << i);
    skipped += expect_same_frame(meshes[i % 3], v, 8 + 8 * (i % 3));
    ++views;
  }
  EXPECT_GT(skipped / views, 0.3) << "the test should skip a good share of the culled faces";
}

// A camera close to a finely tessellated sphere sees many clusters nearly edge-on at its
// silhouette, and from far away every triangle is below a pixel: where snapping decides.
TEST(ClusterCull, SameFrameAtTheSilhouetteAndBelowAPixel) {
  const geometry::Mesh fine = geometry::uv_sphere(1.0f, 400, 200);
  for (const float d : {1.02f, 1.2f, 3.0f, 40.0f, 150.0f}) {
    SCOPED_TRACE(::testing::Message() << "distance " << d);
    expect_same_frame(fine, {{0.3f * d, 0.1f * d, 0.95f * d}, 30, 256, 256}, 16);
  }
}

// Triangles seen nearly edge-on: the eye almost in their plane, on the culled side by a hair,
// where snapping to 1/256 pixel flips some to the kept orientation (so the rasterizer draws
// them). A cluster holding one must not be skipped.
TEST(ClusterCull, EdgeOnTrianglesThatSnappingFlipsAreNeverSkipped) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(-1, 1);
  const View v{{0, 0, 3}, 40, 320, 240};
  geometry::Mesh edge_on;
  for (uint32_t t = 0; t < 20000; ++t) {
    const glm::vec3 a(unit(rng) * 0.8f, unit(rng) * 0.6f, unit(rng) * 0.5f);
    const glm::vec3 ray = glm::normalize(a - v.eye);
    const glm::vec3 across = glm::normalize(glm::cross(ray, glm::vec3(unit(rng), unit(rng), 1)));
    const glm::vec3 normal = glm::cross(across, ray);  // of the plane through the eye
    // Half a pixel across, tilted by up to a few thousandths of a pixel: small enough that the
    // cone test can accept the tilt, close enough to edge-on that snapping can undo it. c
    // projects between a and b: a sliver along the line the plane projects to.
    const float size = 0.005f, tilt = 2e-5f * unit(rng);
    const glm::vec3 b = a + size * across;
    const glm::vec3 c = a + 0.5f * size * across + size * ray + tilt * normal;
    for (const glm::vec3& q : {a, b, c}) {
      edge_on.indices.push_back(uint32_t(edge_on.positions.size()));
      edge_on.positions.push_back(q);
    }
  }
  edge_on.normals.assign(edge_on.positions.size(), glm::vec3(0, 0, 1));
  const Prepared p = prepare(edge_on, v, 1);
  test::TestRasterizer alone(p.config);
  uint32_t drawn = 0, flipped = 0;
  for (uint32_t t = 0; t < edge_on.triangle_count(); ++t) {
    if (submit_alone(alone, edge_on, p, t, 1).drawn == 0) continue;
    ++drawn;
    EXPECT_FALSE(raster::cluster_never_drawn(p.clusters[t], p.view)) << "triangle " << t;
    // Drawn though the eye is on its back side (counter-clockwise front faces): snapping did it.
    const glm::dvec3 q0(edge_on.positions[3 * t]), q1(edge_on.positions[3 * t + 1]),
        q2(edge_on.positions[3 * t + 2]);
    flipped += glm::dot(glm::cross(q1 - q0, q2 - q0), q0 - glm::dvec3(v.eye)) > 0;
  }
  EXPECT_GT(drawn, 100u);
  EXPECT_GT(flipped, 10u) << "the set should hold triangles that snapping flips";
  expect_same_frame(edge_on, v, 4);
}

TEST(ClusterCull, NothingIsSkippedWithoutCulling) {
  const geometry::Mesh sphere = geometry::uv_sphere(1.0f, 48, 24);
  View v{{0, 0, 3}, 40, 320, 240};
  v.cull = raster::CullMode::kNone;
  const Prepared p = prepare(sphere, v, 16);
  for (const ClusterBounds& b : p.clusters) EXPECT_FALSE(raster::cluster_never_drawn(b, p.view));
}

}  // namespace
}  // namespace spectrast
