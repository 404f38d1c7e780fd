// Tile windows (Rasterizer::begin_frame(TileWindow)) and tiles drawn in passes (raster::TilePass)
// give the whole frame's pixels bit for bit: strips of tile rows, single tiles, and a tile's
// triangles split over two passes with its colour and depth kept, for the buffered and the
// direct target, with depth ties decided by submission order.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/tile_renderer.h"

namespace spectrast::test {
namespace {

constexpr int32_t kWidth = 150, kHeight = 100;

struct NameShader {  // a colour naming the fragment: triangle and barycentrics
  using Color = uint64_t;
  Color clear_color() const { return 0x5eed; }
  Color shade(const raster::Fragment& f) const {
    uint64_t h = f.prim * 0x9e3779b97f4a7c15ull;
    for (const float b : f.bary) {
      uint32_t bits;
      __builtin_memcpy(&bits, &b, sizeof bits);
      h = (h ^ bits) * 0xbf58476d1ce4e5b9ull;
    }
    return h;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct Frame {
  std::vector<uint64_t> px = std::vector<uint64_t>(size_t(kWidth) * kHeight, 0);
  void store(int32_t x, int32_t y, const uint64_t& c) { px[size_t(y) * kWidth + x] = c; }
};
struct DirectFrame : Frame {
  static constexpr raster::TargetHooks kTileHooks{.store_fill = true, .shade_direct = true};
  void store_fill(const raster::TileArea& a, const uint64_t& c) {
    for (int32_t y = a.y0; y < a.y1; ++y)
      for (int32_t x = a.x0; x < a.x1; ++x) store(x, y, c);
  }
  bool shades_direct() const { return true; }
  void shade_direct(const NameShader& s, const raster::Fragment& f) { store(f.x, f.y, s.shade(f)); }
};

struct Scene {
  std::vector<raster::WindowVertex> v;
  std::vector<uint32_t> idx;
  Scene() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> x(-20, kWidth + 20), y(-20, kHeight + 20), z(0, 1);
    for (uint32_t t = 0; t < 400; ++t) {
      const float tie = 0.25f;  // every fifth triangle at one depth
      for (int k = 0; k < 3; ++k) {
        idx.push_back(uint32_t(v.size()));
        v.push_back({x(rng), y(rng), t % 5 == 0 ? tie : z(rng)});
      }
    }
  }
  uint32_t triangles() const { return uint32_t(idx.size() / 3); }
  void submit(raster::Rasterizer& r, uint32_t first, uint32_t end) const {
    r.submit_window(v.data(), uint32_t(v.size()), idx.data() + 3 * first, end - first, first);
  }
};

raster::RasterConfig config() {
  raster::RasterConfig c;
  c.width = kWidth;
  c.height = kHeight;
  c.max_vertices_per_submit = 4096;
  c.max_triangles = 4096;
  c.bin_chunks = 4096;
  return c;
}

template <class Target>
class Windows : public ::testing::Test {
 protected:
  Windows()
      : arena_(raster::Rasterizer::arena_bytes(config())),
        workspace_(raster::tile_workspace_bytes<uint64_t>(config())) {
    EXPECT_EQ(r_.init(config(), arena_.data(), arena_.size()), raster::ConfigError::kOk);
  }
  void render(Target& to, raster::TilePass pass = raster::TilePass::kWhole) {
    for (uint32_t t = 0; t < r_.tile_count(); ++t)
      raster::render_tile(r_, t, workspace_.data(), NameShader{}, to, pass);
  }
  std::vector<uint64_t> whole() {
    Target to;
    r_.begin_frame();
    scene_.submit(r_, 0, scene_.triangles());
    render(to);
    return to.px;
  }
  Scene scene_;
  std::vector<unsigned char> arena_;
  std::vector<unsigned char> workspace_;
  raster::Rasterizer r_;
};

using Targets = ::testing::Types<Frame, DirectFrame>;
TYPED_TEST_SUITE(Windows, Targets);

TYPED_TEST(Windows, StripsAndSingleTilesGiveTheWholeFrame) {
  const std::vector<uint64_t> want = this->whole();
  raster::Rasterizer& r = this->r_;
  TypeParam strips, tiles;
  for (uint32_t row = 0; row < r.frame_tiles_y(); ++row) {
    ASSERT_TRUE(r.begin_frame({0, row, r.frame_tiles_x(), 1}));
    this->scene_.submit(r, 0, this->scene_.triangles());
    this->render(strips);
    for (uint32_t col = 0; col < r.frame_tiles_x(); ++col) {
      ASSERT_TRUE(r.begin_frame({col, row, 1, 1}));
      this->scene_.submit(r, 0, this->scene_.triangles());
      EXPECT_EQ(r.origin_x(), int32_t(col) * raster::kTilePx);
      this->render(tiles);
    }
  }
  EXPECT_EQ(strips.px, want);
  EXPECT_EQ(tiles.px, want);
}

// Each tile in two passes (kFirst, kMore), split at several points, among them one that leaves
// the first pass of many tiles without a triangle.
TYPED_TEST(Windows, ResumedTilesGiveTheWholeFrame) {
  const std::vector<uint64_t> want = this->whole();
  raster::Rasterizer& r = this->r_;
  for (const uint32_t split : {1u, 37u, 200u, 399u}) {
    TypeParam to;
    for (uint32_t row = 0; row < r.frame_tiles_y(); ++row) {
      for (uint32_t col = 0; col < r.frame_tiles_x(); ++col) {
        ASSERT_TRUE(r.begin_frame({col, row, 1, 1}));
        this->scene_.submit(r, 0, split);
        this->render(to, raster::TilePass::kFirst);
        ASSERT_TRUE(r.begin_frame({col, row, 1, 1}));
        this->scene_.submit(r, split, this->scene_.triangles());
        this->render(to, raster::TilePass::kMore);
      }
    }
    EXPECT_EQ(to.px, want) << "split at " << split;
  }
}

// A pass rewound to a mark holds what it held then: the same pixels and counts as never having
// taken what followed, in a window and in the whole frame.
TYPED_TEST(Windows, RewindForgetsWhatFollowedTheMark) {
  raster::Rasterizer& r = this->r_;
  const uint32_t half = this->scene_.triangles() / 2;
  for (const bool window : {false, true}) {
    TypeParam want, got;
    const raster::TileWindow w{1, 1, r.frame_tiles_x() - 1, 1};
    window ? (void)r.begin_frame(w) : r.begin_frame();
    this->scene_.submit(r, 0, half);
    const raster::FrameStats stats = r.stats();
    this->render(want);
    window ? (void)r.begin_frame(w) : r.begin_frame();
    this->scene_.submit(r, 0, half);
    const raster::Rasterizer::Mark mark = r.mark();
    this->scene_.submit(r, half, this->scene_.triangles());
    ASSERT_GT(r.stats().setups, stats.setups);
    r.rewind(mark);
    EXPECT_EQ(r.stats().setups, stats.setups);
    EXPECT_EQ(r.stats().bin_entries, stats.bin_entries);
    EXPECT_EQ(r.stats().submitted, stats.submitted);
    this->render(got);
    EXPECT_EQ(got.px, want.px) << (window ? "window" : "frame");
  }
}

TYPED_TEST(Windows, WindowsPastTheFrameAreRefused) {
  raster::Rasterizer& r = this->r_;
  const uint32_t tx = r.frame_tiles_x(), ty = r.frame_tiles_y();
  EXPECT_FALSE(r.begin_frame({0, 0, 0, 1}));
  EXPECT_FALSE(r.begin_frame({tx, 0, 1, 1}));
  EXPECT_FALSE(r.begin_frame({0, ty - 1, 1, 2}));
  EXPECT_FALSE(r.begin_frame({1, 0, tx, 1}));
  EXPECT_TRUE(r.begin_frame({tx - 1, ty - 1, 1, 1}));
  EXPECT_EQ(r.tile_count(), 1u);
}

}  // namespace
}  // namespace spectrast::test
