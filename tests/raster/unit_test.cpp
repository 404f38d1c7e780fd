// Unit tests of the rasterizer's small parts: snapping, clipping, setup, configuration and arena.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raster/clip.h"
#include "raster/outcode.h"
#include "raster/rasterizer.h"
#include "raster/setup.h"
#include "raster/snap.h"
#include "tests/raster/harness.h"

namespace spectrast::raster {
namespace {

TEST(Snap, RoundsToNearestSubpixelWithTiesToEven) {
  EXPECT_EQ(snap_to_subpixel(1.0), 256);
  EXPECT_EQ(snap_to_subpixel(0.5 / 256), 0);    // tie: 0.5 -> 0 (even)
  EXPECT_EQ(snap_to_subpixel(1.5 / 256), 2);    // tie: 1.5 -> 2
  EXPECT_EQ(snap_to_subpixel(2.5 / 256), 2);    // tie: 2.5 -> 2
  EXPECT_EQ(snap_to_subpixel(-0.5 / 256), 0);   // tie: -0.5 -> 0
  EXPECT_EQ(snap_to_subpixel(-1.5 / 256), -2);  // tie: -1.5 -> -2
  EXPECT_EQ(snap_to_subpixel(0.51 / 256), 1);
  EXPECT_EQ(snap_to_subpixel(-0.51 / 256), -1);
  EXPECT_EQ(snap_to_subpixel(100.25), 25664);
}

TEST(Snap, ClampsToTheGuardBandAndNeverOverflows) {
  const int32_t limit = (kGuardBandPx + 2) * kSubpixelOne;
  EXPECT_EQ(snap_to_subpixel(1e30), limit);
  EXPECT_EQ(snap_to_subpixel(-1e30), -limit);
  EXPECT_EQ(snap_to_subpixel(std::numeric_limits<double>::quiet_NaN()), -limit);
}

TEST(Snap, FiniteCheckSeesEveryNonFiniteFloat) {
  EXPECT_TRUE(is_finite(0.0f));
  EXPECT_TRUE(is_finite(std::numeric_limits<float>::max()));
  EXPECT_TRUE(is_finite(std::numeric_limits<float>::denorm_min()));
  EXPECT_FALSE(is_finite(std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(is_finite(-std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(is_finite(std::numeric_limits<float>::quiet_NaN()));
}

ClipPoint point(double x, double y, double z, double w, int vertex) {
  ClipPoint p{{x, y, z, w}, {0, 0, 0}};
  p.bary[vertex] = 1;
  return p;
}

// The vertex pass's shortcut (outcode.h) only where every plane sum, computed as outcode() does
// for build_planes' clip-space viewport, is non-negative: points on and a few ulp either side of
// each plane, at viewport sizes up to the limit. It must also take nearly all inside points.
TEST(Outcode, SymmetricViewportShortcutOnlyWhereEveryPlanePasses) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> size(1, 4096), ulps(-8, 8);
  int inside = 0, taken = 0;
  for (int i = 0; i < 200000; ++i) {
    const double vw = size(rng), vh = size(rng), hx = vw * 0.5, hy = vh * 0.5;
    const double w = i % 5 == 0 ? std::ldexp(1.0, -20 - i % 7) : std::fabs(u(rng)) * 100;
    double p[4] = {u(rng) * w, u(rng) * w, (u(rng) + 1) * 0.5 * w, w};
    // Onto a plane (x = +-w, y = +-w, z = 0 or w, w = kMinW), then a few ulp either way.
    const int k = i % 8;
    if (k < 2) p[0] = k == 0 ? w : -w;
    if (k == 2 || k == 3) p[1] = k == 2 ? w : -w;
    if (k == 4) p[2] = 0;
    if (k == 5) p[2] = w;
    if (k == 6) p[3] = kMinW;
    for (double& c : p) {
      const int n = ulps(rng);
      for (int s = 0; s < std::abs(n); ++s) c = std::nextafter(c, n > 0 ? 1e300 : -1e300);
    }
    const bool passes =
        1.0 * p[3] + -kMinW >= 0 && 1.0 * p[2] + 0.0 >= 0 && -1.0 * p[2] + 1.0 * p[3] + 0.0 >= 0 &&
        hx * p[0] + hx * p[3] + 0.0 >= 0 && -hx * p[0] + (vw - hx) * p[3] + 0.0 >= 0 &&
        -hy * p[1] + hy * p[3] + 0.0 >= 0 && hy * p[1] + (vh - hy) * p[3] + 0.0 >= 0;
    const bool shortcut = inside_symmetric_viewport(p);
    if (shortcut) {
      ASSERT_TRUE(passes) << p[0] << " " << p[1] << " " << p[2] << " " << p[3];
    }
    const bool deep =
        k == 7 && std::fabs(p[0]) < 0.99 * p[3] && std::fabs(p[1]) < 0.99 * p[3] && p[3] >= kMinW;
    inside += deep;
    taken += deep && shortcut;
  }
  EXPECT_GT(inside, 10000);
  EXPECT_EQ(taken, inside);
}

TEST(Clip, TriangleInsideIsUnchanged) {
  const ClipPlane near{{0, 0, 1, 0}, 0};
  const ClipPoint in[3] = {point(0, 0, 0.5, 1, 0), point(1, 0, 0.5, 1, 1), point(0, 1, 0.5, 1, 2)};
  ClipPoint out[kMaxClipPoints];
  ASSERT_EQ(clip_triangle(in, &near, 1, out), 3);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(out[i].pos[k], in[i].pos[k]);
  }
}

TEST(Clip, OneVertexBehindMakesAQuadWhosePointsLieOnThePlane) {
  const ClipPlane near{{0, 0, 1, 0}, 0};  // keep z >= 0
  const ClipPoint in[3] = {point(0, 0, 1, 1, 0), point(1, 0, 1, 1, 1), point(0, 1, -1, 1, 2)};
  ClipPoint out[kMaxClipPoints];
  ASSERT_EQ(clip_triangle(in, &near, 1, out), 4);
  int on_plane = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(out[i].pos[2], 0.0);
    on_plane += out[i].pos[2] == 0.0;
    // Barycentrics reproduce the position from the input triangle.
    for (int k = 0; k < 4; ++k) {
      const double rebuilt = out[i].bary[0] * in[0].pos[k] + out[i].bary[1] * in[1].pos[k] +
                             out[i].bary[2] * in[2].pos[k];
      EXPECT_NEAR(rebuilt, out[i].pos[k], 1e-12);
    }
  }
  EXPECT_EQ(on_plane, 2);
}

TEST(Clip, SharedEdgeGivesBitIdenticalPointsFromBothTriangles) {
  const ClipPlane plane{{1, 0, 0, 0}, -0.3};  // keep x >= 0.3
  const ClipPoint a = point(0.1, 0.2, 0.5, 1, 0), b = point(0.9, 0.7, 0.5, 1, 1);
  const ClipPoint t1[3] = {a, b, point(0.2, 0.9, 0.5, 1, 2)};
  const ClipPoint t2[3] = {b, a, point(0.8, 0.0, 0.5, 1, 2)};  // the edge runs the other way
  ClipPoint o1[kMaxClipPoints], o2[kMaxClipPoints];
  const int n1 = clip_triangle(t1, &plane, 1, o1), n2 = clip_triangle(t2, &plane, 1, o2);
  // The point on the shared edge has zero weight on each triangle's third vertex.
  auto on_shared_edge = [](const ClipPoint* o, int n, ClipPoint* found) {
    int count = 0;
    for (int i = 0; i < n; ++i) {
      if (o[i].bary[2] == 0 && o[i].bary[0] > 0 && o[i].bary[0] < 1) {
        *found = o[i];
        ++count;
      }
    }
    return count;
  };
  ClipPoint p1, p2;
  ASSERT_EQ(on_shared_edge(o1, n1, &p1), 1);
  ASSERT_EQ(on_shared_edge(o2, n2, &p2), 1);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p1.pos[k], p2.pos[k]);
}

TEST(Clip, EverythingOutsideLeavesNothing) {
  const ClipPlane near{{0, 0, 1, 0}, 0};
  const ClipPoint in[3] = {point(0, 0, -1, 1, 0), point(1, 0, -2, 1, 1), point(0, 1, -0.1, 1, 2)};
  ClipPoint out[kMaxClipPoints];
  EXPECT_EQ(clip_triangle(in, &near, 1, out), 0);
}

TEST(Setup, EdgesAreOrientedAndTopLeftBiased) {
  const SetupState state{64, 64, 0, 0};
  // Clockwise on screen: top edge 0->1, right edge 1->2, left edge 2->0.
  const SnappedVertex v[3] = {{0, 0, 0.5f, 1}, {2560, 0, 0.5f, 1}, {0, 2560, 0.5f, 1}};
  TriangleSetup t;
  ASSERT_EQ(setup_triangle(v, state, &t), SetupResult::kOk);
  EXPECT_EQ(t.area2, int64_t{2560} * 2560);
  EXPECT_EQ(t.bias[0], 1);  // opposite v0: the diagonal, a right edge
  EXPECT_EQ(t.bias[1], 0);  // opposite v1: the left edge
  EXPECT_EQ(t.bias[2], 0);  // opposite v2: the top edge
  // The same triangle wound the other way has the same edges, so the same biases and area.
  const SnappedVertex w[3] = {v[0], v[2], v[1]};
  TriangleSetup u;
  ASSERT_EQ(setup_triangle(w, state, &u), SetupResult::kOk);
  EXPECT_EQ(u.area2, t.area2);
  EXPECT_EQ(u.bias[0], 1);
}

TEST(Setup, CullsByOrientationAndDropsZeroArea) {
  const SnappedVertex cw[3] = {{0, 0, 0, 1}, {2560, 0, 0, 1}, {0, 2560, 0, 1}};
  const SnappedVertex line[3] = {{0, 0, 0, 1}, {256, 256, 0, 1}, {512, 512, 0, 1}};
  TriangleSetup t;
  EXPECT_EQ(setup_triangle(cw, {64, 64, 0, -1}, &t), SetupResult::kCulled);
  EXPECT_EQ(setup_triangle(cw, {64, 64, 0, 1}, &t), SetupResult::kOk);
  EXPECT_EQ(setup_triangle(line, {64, 64, 0, 0}, &t), SetupResult::kDegenerate);
}

TEST(Setup, Int32StepsOnlyWhenTheBudgetAllows) {
  const SetupState state{4096, 4096, kMaxSampleOffsetSub, 0};
  const SnappedVertex small[3] = {{0, 0, 0, 1}, {256 * 100, 0, 0, 1}, {0, 256 * 100, 0, 1}};
  const SnappedVertex wide[3] = {{0, 0, 0, 1}, {256 * 8000, 0, 0, 1}, {0, 256 * 8000, 0, 1}};
  TriangleSetup t;
  ASSERT_EQ(setup_triangle(small, state, &t), SetupResult::kOk);
  EXPECT_TRUE(t.fits_int32);
  ASSERT_EQ(setup_triangle(wide, state, &t), SetupResult::kOk);
  EXPECT_FALSE(t.fits_int32);
}

TEST(Config, InvalidConfigsAreRefusedWithAReason) {
  RasterConfig c;
  c.width = 0;
  EXPECT_EQ(Rasterizer::validate(c), ConfigError::kViewportSize);
  c.width = kMaxViewportPx + 1;
  EXPECT_EQ(Rasterizer::validate(c), ConfigError::kViewportSize);
  c.width = 64;
  c.samples = 2;
  EXPECT_EQ(Rasterizer::validate(c), ConfigError::kSampleCount);
  c.samples = 4;
  c.bin_chunks = 0;
  EXPECT_EQ(Rasterizer::validate(c), ConfigError::kZeroCapacity);
  EXPECT_EQ(Rasterizer::arena_bytes(c), 0u);
  EXPECT_STREQ(to_string(ConfigError::kSampleCount), "samples must be 1 or 4");
}

TEST(Config, ArenaSmallerThanMeasuredIsRefused) {
  RasterConfig c;
  const size_t need = Rasterizer::arena_bytes(c);
  ASSERT_GT(need, 0u);
  std::vector<unsigned char> arena(need);
  Rasterizer r;
  EXPECT_EQ(r.init(c, arena.data(), need - 1), ConfigError::kArenaTooSmall);
  EXPECT_EQ(r.init(c, arena.data(), need), ConfigError::kOk);
}

TEST(Capacity, FullBinsDropWholeTrianglesAndSayHowMany) {
  RasterConfig c = test::counting_config(256, 256, 1);
  c.bin_chunks = 70;  // 64 tiles at 32x32: room for one full-screen triangle and a few more
  c.max_triangles = 1000;
  test::TestRasterizer r(c);
  std::vector<WindowVertex> v;
  std::vector<uint32_t> idx;
  for (uint32_t t = 0; t < 100; ++t) {  // each covers the whole viewport
    v.insert(v.end(), {{-300, -300, 0.5f}, {900, -300, 0.5f}, {-300, 900, 0.5f}});
    idx.insert(idx.end(), {3 * t, 3 * t + 1, 3 * t + 2});
  }
  const test::Hits h = r.count_window(v, idx);
  const FrameStats& s = r.stats();
  EXPECT_FALSE(s.complete());
  EXPECT_GT(s.dropped_capacity, 0u);
  EXPECT_EQ(s.drawn + s.dropped_capacity, 100u);
  // Whatever was drawn was drawn whole: every pixel has the same count.
  for (uint32_t n : h.count) ASSERT_EQ(n, s.drawn);
}

TEST(Capacity, TooManyTrianglesOrVerticesAreReportedNotFatal) {
  RasterConfig c = test::counting_config(64, 64, 1);
  c.max_triangles = 3;
  c.max_vertices_per_submit = 9;
  test::TestRasterizer r(c);
  std::vector<WindowVertex> v;
  std::vector<uint32_t> idx;
  for (uint32_t t = 0; t < 4; ++t) {
    v.insert(v.end(), {{1, 1, 0.5f}, {60, 1, 0.5f}, {1, 60, 0.5f}});
    idx.insert(idx.end(), {3 * t, 3 * t + 1, 3 * t + 2});
  }
  r.count_window(v, idx);  // 12 vertices > 9
  EXPECT_EQ(r.stats().dropped_capacity, 4u);
  v.resize(9);
  idx.resize(9);
  r.count_window(v, idx);
  EXPECT_EQ(r.stats().drawn, 3u);
  v.insert(v.end(), {});
  r.count_window(std::vector<WindowVertex>(v.begin(), v.begin() + 9),
                 {0, 1, 2, 3, 4, 5, 6, 7, 8, 0, 1, 2});
  EXPECT_EQ(r.stats().drawn, 3u);
  EXPECT_EQ(r.stats().dropped_capacity, 1u);
}

}  // namespace
}  // namespace spectrast::raster
