// Watertightness by counting: meshes whose union is known, rendered with an additive count per
// sample. Inside the union every sample is hit exactly once, outside never.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/vertex_stage.h"
#include "tests/raster/harness.h"
#include "tests/raster/reference_raster.h"

namespace spectrast::test {
namespace {

// Expected count of a convex polygon's union: 1 where the reference covers a sample with the
// polygon's own boundary edges (fanned from vertex 0), else 0.
Hits convex_union(const std::vector<raster::WindowVertex>& outline, int32_t w, int32_t h,
                  int32_t samples) {
  Hits want(w, h, samples);
  std::vector<SubpixelPoint> p;
  for (const auto& v : outline) p.push_back(reference_snap(v.x, v.y));
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const SubpixelPoint t[3] = {p[0], p[i], p[i + 1]};
    reference_rasterize(t, w, h, samples,
                        [&](int32_t x, int32_t y, int s) { want.add(x, y, s, 0); });
  }
  return want;
}

void expect_counts_equal(const Hits& got, const Hits& want) {
  size_t inside = 0;
  for (size_t i = 0; i < want.count.size(); ++i) {
    ASSERT_LE(want.count[i], 1u);
    ASSERT_EQ(got.count[i], want.count[i]) << "sample index " << i;
    inside += want.count[i];
  }
  EXPECT_GT(inside, 100u);
}

class Watertight : public ::testing::TestWithParam<int> {};

TEST_P(Watertight, FanOfThousandTrianglesAroundAPixelCentre) {
  const int samples = GetParam();
  constexpr int32_t kSize = 160;
  const float cx = 80.5f, cy = 79.5f, radius = 70.0f;  // the hub is a pixel centre
  constexpr int kTriangles = 1000;
  std::vector<raster::WindowVertex> v{{cx, cy, 0.5f}};
  std::vector<raster::WindowVertex> rim;
  for (int i = 0; i < kTriangles; ++i) {
    const double a = 2 * std::numbers::pi * i / kTriangles;
    rim.push_back({cx + radius * float(std::cos(a)), cy + radius * float(std::sin(a)), 0.5f});
  }
  v.insert(v.end(), rim.begin(), rim.end());
  std::vector<uint32_t> idx;
  for (uint32_t i = 0; i < kTriangles; ++i)
    idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % kTriangles});
  TestRasterizer r(counting_config(kSize, kSize, samples));
  const Hits got = r.count_window(v, idx);
  EXPECT_EQ(r.stats().setups + r.stats().degenerate, uint32_t(kTriangles));
  expect_counts_equal(got, convex_union(rim, kSize, kSize, samples));
}

// A 64x64 grid of quads, two triangles each, with the four outer sides straight so the union is
// the rectangle. Interior vertices sit on pixel centres, on pixel edges, or at random 1/256
// positions.
enum class GridVertices { kPixelCentres, kPixelEdges, kRandomSubpixel };

void grid_test(GridVertices kind, int samples) {
  constexpr int kQuads = 64;
  constexpr int32_t kSize = 3 * kQuads + 16;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> jitter(-100, 100);  // 1/256 px
  const float origin = kind == GridVertices::kPixelCentres ? 8.5f : 8.0f;
  std::vector<raster::WindowVertex> v;
  for (int j = 0; j <= kQuads; ++j) {
    for (int i = 0; i <= kQuads; ++i) {
      float x = origin + 3.0f * i, y = origin + 3.0f * j;
      const bool border = i == 0 || j == 0 || i == kQuads || j == kQuads;
      if (kind == GridVertices::kRandomSubpixel && !border) {
        x += jitter(rng) / 256.0f;
        y += jitter(rng) / 256.0f;
      }
      v.push_back({x, y, 0.5f});
    }
  }
  std::vector<uint32_t> idx;
  auto at = [](int i, int j) { return uint32_t(j * (kQuads + 1) + i); };
  for (int j = 0; j < kQuads; ++j) {
    for (int i = 0; i < kQuads; ++i) {
      // Alternate the diagonal so both directions of shared diagonals appear.
      if ((i + j) % 2 == 0) {
        idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1),
                               at(i, j + 1)});
      } else {
        idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1),
                               at(i, j + 1)});
      }
    }
  }
  TestRasterizer r(counting_config(kSize, kSize, samples));
  const Hits got = r.count_window(v, idx);
  const std::vector<raster::WindowVertex> outline = {v[at(0, 0)], v[at(kQuads, 0)],
                                                     v[at(kQuads, kQuads)], v[at(0, kQuads)]};
  expect_counts_equal(got, convex_union(outline, kSize, kSize, samples));
}

TEST_P(Watertight, GridWithVerticesOnPixelCentres) {
  grid_test(GridVertices::kPixelCentres, GetParam());
}
TEST_P(Watertight, GridWithVerticesOnPixelEdges) {
  grid_test(GridVertices::kPixelEdges, GetParam());
}
TEST_P(Watertight, GridWithRandomSubpixelVertices) {
  grid_test(GridVertices::kRandomSubpixel, GetParam());
}

// A closed mesh seen from several views. The projection of a closed surface covers every point
// as often clockwise as counter-clockwise (its degree is zero), so with an exact partition of the
// plane front and back counts agree at every sample. For the convex sphere both are exactly 1
// inside its silhouette and 0 outside.
void closed_mesh_test(bool convex, int samples) {
  constexpr int32_t kW = 180, kH = 130;
  geometry::Mesh mesh = geometry::uv_sphere(1.0f, 48, 24);
  std::mt19937 rng(11);
  if (!convex) {
    std::uniform_real_distribution<float> bump(0.75f, 1.25f);
    for (auto& p : mesh.positions) p *= bump(rng);  // non-convex, still closed
  }
  raster::RasterConfig front_cfg = counting_config(kW, kH, samples);
  front_cfg.cull = raster::CullMode::kBack;
  raster::RasterConfig back_cfg = front_cfg;
  back_cfg.cull = raster::CullMode::kFront;
  TestRasterizer front(front_cfg), back(back_cfg);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  for (int view = 0; view < 6; ++view) {
    geometry::Camera cam;
    cam.eye = glm::vec3(0.2f * view - 0.5f, 0.3f, 3.5f + 0.4f * view);
    glm::mat4 model = glm::rotate(glm::mat4(1), angle(rng), glm::normalize(glm::vec3(1, 2, 3)));
    model = glm::translate(glm::mat4(1), glm::vec3(0.1f * view, -0.05f * view, 0)) * model;
    std::vector<raster::ClipVertex> clip;
    geometry::to_clip(mesh.positions, cam.projection(float(kW) / kH) * cam.view() * model, clip);
    const Hits f = front.count_clip(clip, mesh.indices);
    const Hits b = back.count_clip(clip, mesh.indices);
    size_t covered = 0;
    for (size_t i = 0; i < f.count.size(); ++i) {
      ASSERT_EQ(f.count[i], b.count[i]) << "view " << view << " sample index " << i;
      if (convex) {
        ASSERT_LE(f.count[i], 1u) << "view " << view << " sample index " << i;
      }
      covered += f.count[i] > 0;
    }
    EXPECT_GT(covered, size_t(kW) * kH * samples / 10) << "view " << view;
  }
}

TEST_P(Watertight, ConvexClosedMeshFromSeveralViews) {
  closed_mesh_test(true, GetParam());
}
TEST_P(Watertight, RandomClosedMeshFromSeveralViews) {
  closed_mesh_test(false, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Samples, Watertight, ::testing::Values(1, 4));

}  // namespace
}  // namespace spectrast::test
