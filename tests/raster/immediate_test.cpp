// Immediate windows (RasterConfig::immediate, Rasterizer::begin_immediate with
// raster::draw_immediate) give the tile renderer's frame: the same covered pixels and depth-test
// winners, with its depths and (in Q2.30) barycentrics by the float plane, and within
// immediate_plane.h's bounds of them by the integer one, for
// strips of any height, with micro-triangles, triangles too large for the int32 walk, pieces
// clipped at the near plane and the guard band, and depth ties decided by submission order; and
// the integer depth and weights against the float plane and barycentrics they replace.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "raster/immediate_triangle.h"
#include "raster/tile_renderer.h"

namespace spectrast::test {
namespace {

constexpr int32_t kWidth = 150, kHeight = 100;

// What a pixel ended as: its triangle (kNone: none), barycentrics and depth.
struct Sample {
  static constexpr uint32_t kNone = ~0u;
  uint32_t prim = kNone;
  float bary[3] = {0, 0, 0};
  float depth = 1.0f;
};

struct SampleShader {
  using Color = Sample;
  Color clear_color() const { return {}; }
  Color shade(const raster::Fragment& f) const {
    return {f.prim, {f.bary[0], f.bary[1], f.bary[2]}, f.depth};
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct Frame {
  std::vector<Sample> px = std::vector<Sample>(size_t(kWidth) * kHeight);
  void store(int32_t x, int32_t y, const Sample& c) { px[size_t(y) * kWidth + x] = c; }
};

// Worst differences of an immediate frame from the tiled one where both kept one triangle; the
// pixels whose triangle (or its absence) differs are counted.
struct Difference {
  size_t other_triangle = 0;
  double bary = 0, depth = 0;
};
Difference compare(const Frame& immediate, const Frame& tiled) {
  Difference d;
  for (size_t i = 0; i < tiled.px.size(); ++i) {
    const Sample &a = immediate.px[i], &b = tiled.px[i];
    if (a.prim != b.prim) {
      ++d.other_triangle;
      continue;
    }
    if (a.prim == Sample::kNone) continue;
    for (int k = 0; k < 3; ++k) d.bary = std::max(d.bary, double(std::fabs(a.bary[k] - b.bary[k])));
    d.depth = std::max(d.depth, double(std::fabs(a.depth - b.depth)));
  }
  return d;
}

// Triangles of every size in clip space: micro ones, screen-filling ones, ones through the near
// plane and ones reaching past the guard band; every seventh at one depth, nearest.
struct Scene {
  std::vector<raster::ClipVertex> v;
  std::vector<uint32_t> idx;
  Scene() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), z(0.05f, 0.95f), w(0.5f, 2.0f);
    std::uniform_real_distribution<float> tiny(-0.02f, 0.02f);
    for (uint32_t t = 0; t < 600; ++t) {
      const float cx = u(rng), cy = u(rng), wc = w(rng);
      for (int k = 0; k < 3; ++k) {
        raster::ClipVertex c{};
        switch (t % 4) {
          case 0:  // micro: a pixel or two
            c = {(cx + tiny(rng)) * wc, (cy + tiny(rng)) * wc, z(rng) * wc, wc};
            break;
          case 1:  // anywhere, mostly large
            c = {u(rng) * wc, u(rng) * wc, z(rng) * wc, wc};
            break;
          case 2: {  // through the near plane: one vertex behind the eye
            const float wk = k == 0 ? -0.4f : wc;
            c = {u(rng) * 0.5f, u(rng) * 0.5f, k == 0 ? -0.6f : z(rng) * wk, wk};
            break;
          }
          default:  // far past the guard band on one side
            c = {(k == 1 ? 400.0f : u(rng)) * wc, u(rng) * wc, z(rng) * wc, wc};
        }
        if (t % 7 == 0) c.z = 0.03125f * c.w;  // in front of the rest: the ties show
        idx.push_back(uint32_t(v.size()));
        v.push_back(c);
      }
    }
  }
  uint32_t triangles() const { return uint32_t(idx.size() / 3); }
};

raster::RasterConfig config(bool immediate) {
  raster::RasterConfig c;
  c.width = kWidth;
  c.height = kHeight;
  c.cull = raster::CullMode::kNone;
  c.max_vertices_per_submit = 4096;
  c.immediate = immediate;
  c.max_triangles = immediate ? 0 : 8192;
  c.bin_chunks = immediate ? 0 : 8192;
  c.max_clipped = immediate ? 1 : 1024;
  return c;
}

// The sink: the strip's pixels and depth, each covered pixel recorded as SampleShader does.
template <class Plane>
struct Strip {
  Frame* frame;
  raster::DepthWindow depth;
  static raster::SetupResult draw(void* user, const raster::SnappedVertex v[3], int64_t area2,
                                  uint32_t prim, const raster::ClipPolygon* poly,
                                  const uint8_t fan[3]) {
    Strip& s = *static_cast<Strip*>(user);
    return raster::draw_immediate<Plane>(
        v, area2, s.depth, [&](int32_t x, int32_t y, const typename Plane::Weight q[3]) {
          constexpr float kUnit = std::is_same_v<typename Plane::Weight, float> ? 1.0f : 0x1p-30f;
          const float w[3] = {float(q[0]) * kUnit, float(q[1]) * kUnit, float(q[2]) * kUnit};
          Sample out{prim, {w[0], w[1], w[2]}, 0};
          if (poly != nullptr) {
            for (int i = 0; i < 3; ++i) {
              out.bary[i] = w[0] * poly->bary[fan[0]][i] + w[1] * poly->bary[fan[1]][i] +
                            w[2] * poly->bary[fan[2]][i];
            }
          }
          const auto z = static_cast<const typename Plane::Depth*>(
              s.depth.depth)[(y - s.depth.y0) * s.depth.stride + (x - s.depth.x0)];
          out.depth = std::is_same_v<typename Plane::Depth, float> ? float(z) : float(z) * 0x1p-28f;
          s.frame->store(x, y, out);
        });
  }
};

// A strip's depth buffer at the far plane.
template <class Plane>
std::vector<typename Plane::Depth> far_depth(size_t n) {
  return std::vector<typename Plane::Depth>(n, Plane::kFar);
}

// The bounds each plane keeps to against the tile renderer's float depths and barycentrics.
struct Tolerance {
  double depth, bary;
};
// FloatPlane: its depths and weights exactly.
template <class Plane>
constexpr Tolerance kTolerance{0, 0};
template <>
constexpr Tolerance kTolerance<raster::ImmediatePlane>{0x1p-23, 0x1p-15};

template <class T>
class ImmediatePlanes : public ::testing::Test {};
using Planes = ::testing::Types<raster::FloatPlane, raster::ImmediatePlane>;
TYPED_TEST_SUITE(ImmediatePlanes, Planes);

Frame tiled(const Scene& scene, raster::FrameStats* stats) {
  const raster::RasterConfig c = config(false);
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  std::vector<unsigned char> workspace(raster::tile_workspace_bytes<Sample>(c));
  raster::Rasterizer r;
  EXPECT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  r.begin_frame();
  r.submit_clip(scene.v.data(), uint32_t(scene.v.size()), scene.idx.data(), scene.triangles(), 0);
  Frame to;
  for (uint32_t t = 0; t < r.tile_count(); ++t)
    raster::render_tile(r, t, workspace.data(), SampleShader{}, to);
  *stats = r.stats();
  return to;
}

TYPED_TEST(ImmediatePlanes, StripsOfAnyHeightGiveTheTiledFrame) {
  using Plane = TypeParam;
  const Scene scene;
  raster::FrameStats tiled_stats;
  const Frame want = tiled(scene, &tiled_stats);
  EXPECT_GT(tiled_stats.clipped, 100u);
  EXPECT_GT(tiled_stats.wide_setups, 0u) << "no triangle took the 64-bit steps";

  const raster::RasterConfig c = config(true);
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  ASSERT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  for (const int32_t rows : {1, 7, 32, kHeight}) {
    Frame to;
    std::vector<typename Plane::Depth> depth;
    raster::FrameStats sum;
    for (int32_t y0 = 0; y0 < kHeight; y0 += rows) {
      const int32_t y1 = y0 + rows < kHeight ? y0 + rows : kHeight;
      depth = far_depth<Plane>(size_t(kWidth) * rows);
      Strip<Plane> strip{&to, {depth.data(), 0, y0, kWidth, y1, kWidth}};
      ASSERT_TRUE(r.begin_immediate({0, y0, kWidth, y1}, {&strip, &Strip<Plane>::draw}));
      r.submit_clip(scene.v.data(), uint32_t(scene.v.size()), scene.idx.data(), scene.triangles(),
                    0);
      EXPECT_EQ(r.stats().submitted, r.stats().accounted());
      sum += r.stats();
    }
    // The same winners everywhere (the scene's depths are far apart but for its exact ties).
    // The integer plane: depths within 2^-23 (the float depth's own rounding, 2^-24 near 1, and
    // the integer's) and weights within 2^-15 (1.2e-5 seen, on the clipped pieces' large 1/w
    // ratios: immediate_plane.h).
    const Difference d = compare(to, want);
    EXPECT_EQ(d.other_triangle, 0u) << rows << " rows a strip";
    EXPECT_LE(d.depth, kTolerance<Plane>.depth) << rows << " rows a strip";
    EXPECT_LE(d.bary, kTolerance<Plane>.bary) << rows << " rows a strip";
    EXPECT_TRUE(sum.complete());
    if (rows == kHeight) {
      EXPECT_EQ(sum.drawn, tiled_stats.drawn);
      EXPECT_EQ(sum.clipped, tiled_stats.clipped);
    }
  }
}

// Snapped triangles handed over with Reach::kInsideWindow skip the per-triangle window test, and
// a wrong hint costs nothing but that: a triangle outside the strip draws nothing (the sink's
// draw keeps to its window), so the frame and the accounting equal those of kUnknown.
TYPED_TEST(ImmediatePlanes, AnInsideWindowHintNeverChangesTheFrame) {
  using Plane = TypeParam;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int32_t> x(-20 * 256, (kWidth + 20) * 256);
  std::uniform_int_distribution<int32_t> y(-20 * 256, (kHeight + 20) * 256);
  std::uniform_int_distribution<int32_t> d(-6 * 256, 6 * 256);
  std::uniform_real_distribution<float> z(0.05f, 0.95f);
  std::vector<raster::SnappedVertex> v;
  for (int t = 0; t < 85; ++t) {  // 255 vertices: uint8 indices
    const int32_t cx = x(rng), cy = y(rng);
    for (int k = 0; k < 3; ++k) v.push_back({cx + d(rng), cy + d(rng), z(rng), 1.0f});
  }
  std::vector<uint8_t> idx(v.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = uint8_t(i);
  const raster::RasterConfig c = config(true);
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  ASSERT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  const auto draw = [&](raster::Rasterizer::Reach reach, raster::FrameStats* sum) {
    Frame to;
    std::vector<typename Plane::Depth> depth;
    for (int32_t y0 = 0; y0 < kHeight; y0 += 32) {
      const int32_t y1 = y0 + 32 < kHeight ? y0 + 32 : kHeight;
      depth = far_depth<Plane>(size_t(kWidth) * 32);
      Strip<Plane> strip{&to, {depth.data(), 0, y0, kWidth, y1, kWidth}};
      EXPECT_TRUE(r.begin_immediate({0, y0, kWidth, y1}, {&strip, &Strip<Plane>::draw}));
      r.submit_snapped(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3), 0,
                       reach);
      EXPECT_EQ(r.stats().submitted, r.stats().accounted());
      *sum += r.stats();
    }
    return to;
  };
  raster::FrameStats tested, hinted;
  const Frame want = draw(raster::Rasterizer::Reach::kUnknown, &tested);
  const Frame hint = draw(raster::Rasterizer::Reach::kInsideWindow, &hinted);
  EXPECT_EQ(std::memcmp(hint.px.data(), want.px.data(), want.px.size() * sizeof(Sample)), 0);
  EXPECT_EQ(hinted.drawn, tested.drawn);
  EXPECT_GT(tested.outside, 0u);
  EXPECT_TRUE(std::any_of(want.px.begin(), want.px.end(),
                          [](const Sample& p) { return p.prim != Sample::kNone; }));
}

// An immediate rasterizer and one float strip over the whole frame.
struct WholeFrame {
  raster::RasterConfig c = config(true);
  std::vector<unsigned char> arena = std::vector<unsigned char>(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  Frame to;
  std::vector<float> depth = far_depth<raster::FloatPlane>(size_t(kWidth) * kHeight);
  Strip<raster::FloatPlane> strip{&to, {depth.data(), 0, 0, kWidth, kHeight, kWidth}};
};

TEST(Immediate, RefusesWhatItCannotDraw) {
  WholeFrame w;
  auto& [c, arena, r, to, depth, strip] = w;
  ASSERT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  EXPECT_FALSE(r.begin_immediate({0, 0, kWidth, kHeight}, {&strip, nullptr}));  // no sink
  EXPECT_FALSE(
      r.begin_immediate({0, 10, kWidth, 10}, {&strip, &Strip<raster::FloatPlane>::draw}));  // empty
  EXPECT_FALSE(
      r.begin_immediate({0, 0, kWidth, kHeight + 1}, {&strip, &Strip<raster::FloatPlane>::draw}));
  EXPECT_FALSE(r.begin_frame(raster::TileWindow{0, 0, 1, 1}));  // no bins for a tiled window

  raster::Rasterizer tiled_r;
  const raster::RasterConfig t = config(false);
  std::vector<unsigned char> tiled_arena(raster::Rasterizer::arena_bytes(t));
  ASSERT_EQ(tiled_r.init(t, tiled_arena.data(), tiled_arena.size()), raster::ConfigError::kOk);
  EXPECT_FALSE(
      tiled_r.begin_immediate({0, 0, kWidth, kHeight}, {&strip, &Strip<raster::FloatPlane>::draw}));
  EXPECT_LT(raster::Rasterizer::arena_bytes(c), raster::Rasterizer::arena_bytes(t) / 10);
}

// A strip that hands the next the triangles reaching below it (submit_snapped_strip) draws the
// frame submit_snapped draws strip by strip, with the same triangles drawn; the triangles it does
// not test again are only ones the next strip would have found outside it.
TYPED_TEST(ImmediatePlanes, CarryingTrianglesToTheNextStripNeverChangesTheFrame) {
  using Plane = TypeParam;
  std::mt19937 rng(29);
  std::uniform_int_distribution<int32_t> x(-20 * 256, (kWidth + 20) * 256);
  std::uniform_int_distribution<int32_t> y(-20 * 256, (kHeight + 20) * 256);
  std::uniform_int_distribution<int32_t> d(-40 * 256, 40 * 256);  // many cross a strip boundary
  std::uniform_real_distribution<float> z(0.05f, 0.95f);
  std::vector<raster::SnappedVertex> v;
  for (int t = 0; t < 85; ++t) {
    const int32_t cx = x(rng), cy = y(rng);
    for (int k = 0; k < 3; ++k) v.push_back({cx + d(rng), cy + d(rng), z(rng), 1.0f});
  }
  std::vector<uint8_t> idx(v.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = uint8_t(i);
  const uint32_t triangles = uint32_t(idx.size() / 3);
  const raster::RasterConfig c = config(true);
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  ASSERT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  const auto draw = [&](bool carry, raster::FrameStats* sum) {
    Frame to;
    std::vector<typename Plane::Depth> depth;
    raster::Rasterizer::TriangleMask mask{};  // taken and carried in place, as the renderer does
    for (int32_t y0 = 0, n = 0; y0 < kHeight; y0 += 24, ++n) {  // 24: strips end mid-tile
      const int32_t y1 = y0 + 24 < kHeight ? y0 + 24 : kHeight;
      depth = far_depth<Plane>(size_t(kWidth) * 24);
      Strip<Plane> strip{&to, {depth.data(), 0, y0, kWidth, y1, kWidth}};
      EXPECT_TRUE(r.begin_immediate({0, y0, kWidth, y1}, {&strip, &Strip<Plane>::draw}));
      if (carry) {
        r.submit_snapped_strip(v.data(), uint32_t(v.size()), idx.data(), triangles, 0,
                               n == 0 ? nullptr : &mask, &mask);
      } else {
        r.submit_snapped(v.data(), uint32_t(v.size()), idx.data(), triangles, 0);
      }
      EXPECT_EQ(r.stats().submitted, r.stats().accounted());
      *sum += r.stats();
    }
    return to;
  };
  raster::FrameStats tested, carried;
  const Frame want = draw(false, &tested);
  const Frame got = draw(true, &carried);
  EXPECT_EQ(std::memcmp(got.px.data(), want.px.data(), want.px.size() * sizeof(Sample)), 0);
  EXPECT_EQ(carried.drawn, tested.drawn);
  EXPECT_LT(carried.submitted, tested.submitted);
  EXPECT_LT(carried.outside, tested.outside);  // those left above are not tested again
  EXPECT_TRUE(std::any_of(want.px.begin(), want.px.end(),
                          [](const Sample& p) { return p.prim != Sample::kNone; }));
}

TEST(Immediate, AStripOfMoreTrianglesThanAMaskHoldsIsCountedDropped) {
  WholeFrame w;
  auto& [c, arena, r, to, depth, strip] = w;
  ASSERT_EQ(r.init(c, arena.data(), arena.size()), raster::ConfigError::kOk);
  ASSERT_TRUE(
      r.begin_immediate({0, 0, kWidth, kHeight}, {&strip, &Strip<raster::FloatPlane>::draw}));
  const raster::SnappedVertex v[3] = {{0, 0, 0.5f, 1}, {0, 2560, 0.5f, 1}, {2560, 0, 0.5f, 1}};
  const uint32_t n = raster::Rasterizer::kMaskTriangles + 1;
  std::vector<uint8_t> idx(3 * n);
  for (uint32_t t = 0; t < n; ++t)
    for (uint32_t k = 0; k < 3; ++k) idx[3 * t + k] = uint8_t(k);
  raster::Rasterizer::TriangleMask carry{};
  r.submit_snapped_strip(v, 3, idx.data(), n, 0, nullptr, &carry);
  EXPECT_EQ(r.stats().dropped_capacity, n);
  EXPECT_EQ(r.stats().drawn, 0u);
  EXPECT_FALSE(r.stats().complete());
}

}  // namespace
}  // namespace spectrast::test
