// Extreme geometry: slivers, vertices millions of pixels away, w near zero and behind the eye,
// non-finite coordinates. No crash, no sanitizer report, no holes and no spurious pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>
#include <limits>
#include <random>

#include <glm/glm.hpp>

#include "geometry/vertex_stage.h"
#include "tests/raster/harness.h"
#include "tests/raster/reference_raster.h"

namespace spectrast::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Hits reference_hits(const std::vector<raster::WindowVertex>& v, int32_t w, int32_t h, int s) {
  Hits want(w, h, s);
  for (uint32_t t = 0; t * 3 < v.size(); ++t) {
    SubpixelPoint p[3];
    for (int i = 0; i < 3; ++i) p[i] = reference_snap(v[3 * t + i].x, v[3 * t + i].y);
    reference_rasterize(p, w, h, s, [&](int32_t x, int32_t y, int k) { want.add(x, y, k, t); });
  }
  return want;
}

std::vector<uint32_t> iota_indices(size_t n) {
  std::vector<uint32_t> idx(n);
  for (size_t i = 0; i < n; ++i) idx[i] = uint32_t(i);
  return idx;
}

TEST(ExtremeGeometry, SliversThinnerThanASubpixel) {
  constexpr int32_t kW = 120, kH = 90;
  std::vector<raster::WindowVertex> v = {
      // Collapses to a line after snapping: zero area, dropped and counted.
      {3.0f, 3.0f, 0.5f},
      {110.0f, 80.0f, 0.5f},
      {56.5f + 0.001f, 41.5f, 0.5f},
      // One subpixel wide, 100 pixels long, through pixel centres.
      {10.5f, 10.5f, 0.5f},
      {110.5f, 10.5f + 1.0f / 256, 0.5f},
      {10.5f, 10.5f + 1.0f / 256, 0.5f},
      // Diagonal sliver, 1/256 pixel at its widest.
      {0.0f, 89.0f, 0.5f},
      {119.0f, 0.0f, 0.5f},
      {119.0f + 1.0f / 256, 0.0f, 0.5f}};
  for (int samples : {1, 4}) {
    TestRasterizer r(counting_config(kW, kH, samples));
    const Hits got = r.count_window(v, iota_indices(v.size()));
    EXPECT_EQ(r.stats().degenerate, 1u);
    const Hits want = reference_hits(v, kW, kH, samples);
    EXPECT_EQ(got.count, want.count);
    EXPECT_EQ(got.prims, want.prims);
  }
}

// Vertices at +-1e7 pixels are clipped to the guard band before snapping, so an edge may move by
// a fraction of a subpixel. Every disagreement with the exact (128-bit, unclipped) reference
// must lie within 2 subpixels (1/128 pixel) of an edge: no holes, no spurious pixels.
TEST(ExtremeGeometry, VerticesTenMillionPixelsAway) {
  constexpr int32_t kW = 160, kH = 120;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> far(-1e7f, 1e7f), near_x(0, kW), near_y(0, kH);
  for (int samples : {1, 4}) {
    TestRasterizer r(counting_config(kW, kH, samples));
    std::vector<raster::WindowVertex> v;
    for (int t = 0; t < 200; ++t) {
      v.push_back({near_x(rng), near_y(rng), 0.5f});
      v.push_back({far(rng), far(rng), 0.5f});
      v.push_back({t % 2 ? far(rng) : 1e7f, t % 3 ? far(rng) : -1e7f, 0.5f});
    }
    size_t covered = 0, near_edge = 0;
    for (uint32_t t = 0; t < 200; ++t) {
      const std::vector<raster::WindowVertex> one(v.begin() + 3 * t, v.begin() + 3 * t + 3);
      const Hits got = r.count_window(one, {0, 1, 2});
      const Hits want = reference_hits(one, kW, kH, samples);
      SubpixelPoint p[3];
      for (int i = 0; i < 3; ++i) p[i] = reference_snap(one[i].x, one[i].y);
      for (int32_t y = 0; y < kH; ++y) {
        for (int32_t x = 0; x < kW; ++x) {
          for (int s = 0; s < samples; ++s) {
            const size_t i = got.index(x, y, s);
            covered += want.count[i];
            if (got.count[i] == want.count[i]) continue;
            const int64_t dx = samples == 4 ? (int64_t[]){-32, 96, -96, 32}[s] : 0;
            const int64_t dy = samples == 4 ? (int64_t[]){-96, -32, 32, 96}[s] : 0;
            const double d =
                distance_to_edges(p, int64_t{x} * 256 + 128 + dx, int64_t{y} * 256 + 128 + dy);
            ASSERT_LT(d, 2.0) << "triangle " << t << " pixel " << x << "," << y;
            ++near_edge;
          }
        }
      }
    }
    EXPECT_GT(covered, 100000u);
    EXPECT_LT(near_edge, covered / 1000);
  }
}

// A floor quad reaching from far in front of the camera to behind it: two of its vertices have
// negative w. Coverage must equal the analytic ray-plane test at every pixel whose neighbours
// all agree with it (the silhouette's own pixels are left to the fill rule).
TEST(ExtremeGeometry, QuadBehindTheEyeMatchesAnalyticCoverage) {
  constexpr int32_t kW = 160, kH = 120;
  geometry::Camera cam;
  cam.eye = {0, 0, 0};
  cam.target = {0, 0, -1};
  cam.fov_y_deg = 60;
  cam.near_plane = 0.1f;
  const float aspect = float(kW) / kH;
  const glm::mat4 vp = cam.projection(aspect) * cam.view();
  const std::vector<glm::vec3> quad = {{-3, -1, -60}, {3, -1, -60}, {3, -1, 20}, {-3, -1, 20}};
  std::vector<raster::ClipVertex> clip;
  geometry::to_clip(quad, vp, clip);
  ASSERT_LT(clip[2].w, 0.0f);  // behind the eye
  TestRasterizer r(counting_config(kW, kH, 1));
  const Hits got = r.count_clip(clip, {0, 3, 2, 0, 2, 1});
  EXPECT_EQ(r.stats().clipped, 2u);

  const double tan_half = std::tan(glm::radians(30.0));
  auto analytic = [&](int32_t x, int32_t y) {
    const double dx = ((x + 0.5) / kW * 2 - 1) * tan_half * aspect;
    const double dy = (1 - (y + 0.5) / kH * 2) * tan_half;
    if (dy >= 0) return 0;
    const double t = -1 / dy;  // view depth of the hit on y = -1
    return (std::fabs(t * dx) <= 3 && t <= 60 && t >= cam.near_plane) ? 1 : 0;
  };
  size_t checked = 0, inside = 0;
  for (int32_t y = 1; y + 1 < kH; ++y) {
    for (int32_t x = 1; x + 1 < kW; ++x) {
      const int a = analytic(x, y);
      bool interior = true;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) interior = interior && analytic(x + i, y + j) == a;
      if (!interior) continue;
      ASSERT_EQ(int(got.count[got.index(x, y, 0)]), a) << "pixel " << x << "," << y;
      ++checked;
      inside += a;
    }
  }
  EXPECT_GT(inside, 3000u);
  EXPECT_GT(checked, size_t(kW) * kH * 8 / 10);
}

TEST(ExtremeGeometry, WNearZeroAndNegativeIsRejectedOrClippedSafely) {
  TestRasterizer r(counting_config(64, 64, 4));
  const float tiny = std::numeric_limits<float>::denorm_min();
  const std::vector<raster::ClipVertex> v = {
      {0, 0, 0, 0},
      {1, 0, 0, 0},
      {0, 1, 0, 0},  // w == 0 everywhere
      {0, 0, 0, -1e-9f},
      {1, 0, 0, tiny},
      {0, 1, 0, 1e-30f},  // tiny and negative w
      {-1, -1, 0.5f, -1},
      {1, -1, 0.5f, -2},
      {0, 1, 0.5f, -3},  // wholly behind the eye
      {-3e38f, 0, 0, 1},
      {3e38f, 3e38f, 0, 1e-7f},
      {0, -3e38f, 3e38f, 3e38f},  // huge finite
  };
  r.count_clip(v, iota_indices(v.size()));
  const raster::FrameStats& s = r.stats();
  EXPECT_EQ(s.submitted, 4u);
  EXPECT_GE(s.outside, 3u);
  EXPECT_EQ(s.submitted, s.accounted());

  // Its apex has w = 1e-7, so it projects five million pixels up: clipped to the guard band it
  // still covers the column above its base, once per sample.
  const std::vector<raster::ClipVertex> spike = {
      {-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.5f, 0.5e-7f, 1e-7f}};
  const Hits got = r.count_clip(spike, {0, 1, 2});
  EXPECT_EQ(r.stats().clipped, 1u);
  size_t hits = 0;
  for (uint32_t c : got.count) {
    ASSERT_LE(c, 1u);
    hits += c;
  }
  EXPECT_GT(hits, 64u * 64 * 4 / 4);
}

TEST(ExtremeGeometry, NonFiniteCoordinatesAreDroppedAndCounted) {
  constexpr int32_t kW = 64, kH = 48;
  const std::vector<raster::WindowVertex> good = {{2, 2, 0.5f}, {60, 5, 0.5f}, {30, 45, 0.5f}};
  TestRasterizer r(counting_config(kW, kH, 1));
  const Hits clean = r.count_window(good, {0, 1, 2});
  std::vector<raster::WindowVertex> v = good;
  const float bad[] = {kNaN, kInf, -kInf};
  for (float b : bad) {
    v.insert(v.end(), {{b, 2, 0.5f}, {60, 5, 0.5f}, {30, 45, 0.5f}});
    v.insert(v.end(), {{2, 2, 0.5f}, {60, b, 0.5f}, {30, 45, 0.5f}});
    v.insert(v.end(), {{2, 2, 0.5f}, {60, 5, 0.5f}, {30, 45, b}});
  }
  const Hits got = r.count_window(v, iota_indices(v.size()));
  EXPECT_EQ(r.stats().non_finite, 9u);
  EXPECT_EQ(got.count, clean.count);

  std::vector<raster::ClipVertex> c = {{0, 0, 0.5f, kNaN}, {1, 0, 0.5f, 1}, {0, 1, 0.5f, 1}};
  r.count_clip(c, {0, 1, 2});
  EXPECT_EQ(r.stats().non_finite, 1u);
  EXPECT_EQ(r.stats().setups, 0u);
}

TEST(ExtremeGeometry, OutOfRangeIndicesAreDroppedAndCounted) {
  TestRasterizer r(counting_config(32, 32, 1));
  const std::vector<raster::WindowVertex> v = {{1, 1, 0.5f}, {30, 1, 0.5f}, {1, 30, 0.5f}};
  r.count_window(v, {0, 1, 2, 0, 1, 3, 7, 8, 9});
  EXPECT_EQ(r.stats().non_finite, 2u);
  EXPECT_EQ(r.stats().setups, 1u);
}

// Every fragment's barycentrics lie in [0, 1] up to rounding: each is a non-negative term over
// the sum of all three, or a convex combination of clip points' barycentrics. The fixed-point
// firmware converts them to Q2.30 without range tests on this (fx::bary_q30_inside).
struct BaryRange {
  float lo = 1, hi = 0;
};
struct BaryRangeShader {
  using Color = uint8_t;
  BaryRange* range;
  Color clear_color() const { return 0; }
  Color shade(const raster::Fragment& f) const {
    for (float b : f.bary) range->lo = std::min(range->lo, b), range->hi = std::max(range->hi, b);
    return 1;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

TEST(ExtremeGeometry, BarycentricsOfShadedSamplesAreInTheUnitInterval) {
  constexpr int32_t kW = 160, kH = 120;
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> xy(-3, 3), z(-0.5f, 1.5f), w(-0.5f, 4);
  for (int samples : {1, 4}) {
    for (raster::ShadingRate rate :
         {raster::ShadingRate::kPerPixel, raster::ShadingRate::kPerSample}) {
      raster::RasterConfig c = counting_config(kW, kH, samples);
      c.shading_rate = rate;
      TestRasterizer r(c);
      std::vector<raster::ClipVertex> v;
      std::vector<uint32_t> idx;
      for (uint32_t t = 0; t < 600; ++t) {  // many crossing the near plane or behind the eye
        for (int k = 0; k < 3; ++k) {
          const float wk = w(rng);
          v.push_back({xy(rng) * std::fabs(wk), xy(rng) * std::fabs(wk), z(rng) * wk, wk});
          idx.push_back(3 * t + uint32_t(k));
        }
      }
      r.rasterizer().begin_frame();
      r.rasterizer().submit_clip(v.data(), uint32_t(v.size()), idx.data(), 600, 0);
      EXPECT_GT(r.stats().clipped, 50u);
      BaryRange range;
      BaryRangeShader shader{&range};
      NullTarget target;
      r.render(shader, target);
      EXPECT_GE(range.lo, 0.0f) << samples << " samples";
      EXPECT_LE(range.hi, 1.0f + 1e-5f) << samples << " samples";
      EXPECT_GT(range.hi, 0.99f);  // fragments were shaded
    }
  }
}

}  // namespace
}  // namespace spectrast::test
