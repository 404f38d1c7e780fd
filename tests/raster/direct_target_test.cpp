// A target that takes one-sample fragments straight from the tile job (shades_direct) must get
// the frame the tile's colour buffer and resolve give: the clear colour where nothing is drawn,
// the last fragment to pass the depth test elsewhere, for every depth state.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/raster/harness.h"

namespace spectrast::test {
namespace {

// A colour that names the fragment: its triangle and barycentrics' bits.
struct MixShader {
  using Color = uint64_t;
  Color clear_color() const { return 0x5eed; }
  Color shade(const raster::Fragment& f) const {
    uint64_t h = Hits::mix(f.prim);
    for (const float b : f.bary) {
      uint32_t bits;
      __builtin_memcpy(&bits, &b, sizeof bits);
      h = Hits::mix(uint32_t(h) ^ bits) ^ (h >> 32);
    }
    return h;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct BufferedFrame {
  static constexpr raster::TargetHooks kTileHooks{.store_fill = true};
  int32_t width;
  std::vector<uint64_t>* px;
  void store(int32_t x, int32_t y, const uint64_t& c) { (*px)[size_t(y) * width + x] = c; }
  void store_fill(const raster::TileArea& a, const uint64_t& c) {
    for (int32_t y = a.y0; y < a.y1; ++y)
      for (int32_t x = a.x0; x < a.x1; ++x) store(x, y, c);
  }
};

struct DirectFrame : BufferedFrame {
  static constexpr raster::TargetHooks kTileHooks{.store_fill = true, .shade_direct = true};
  uint32_t* direct_fragments;
  bool shades_direct() const { return true; }
  void shade_direct(const MixShader& s, const raster::Fragment& f) {
    store(f.x, f.y, s.shade(f));
    ++*direct_fragments;
  }
};

// Overlapping triangles at random depths, some of them at one depth (ties), drawn in one submit.
std::vector<uint64_t> draw(const raster::RasterConfig& c, bool direct, uint32_t* direct_count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> x(-10, float(c.width) + 10), y(-10, float(c.height) + 10),
      z(0, 1);
  std::vector<raster::WindowVertex> v;
  std::vector<uint32_t> idx;
  for (uint32_t t = 0; t < 300; ++t) {
    const float depth = t % 4 == 0 ? 0.5f : z(rng);
    for (int k = 0; k < 3; ++k) {
      idx.push_back(uint32_t(v.size()));
      v.push_back({x(rng), y(rng), t % 3 == 0 ? depth : z(rng)});
    }
  }
  TestRasterizer r(c);
  r.rasterizer().begin_frame();
  r.rasterizer().submit_window(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3),
                               0);
  std::vector<uint64_t> px(size_t(c.width) * c.height, 0);
  if (direct) {
    DirectFrame f{{c.width, &px}, direct_count};
    r.render(MixShader{}, f);
  } else {
    BufferedFrame f{c.width, &px};
    r.render(MixShader{}, f);
  }
  return px;
}

TEST(DirectTarget, SameFrameAsTheColourBufferForEveryDepthState) {
  for (const auto format : {raster::DepthFormat::kFloat32, raster::DepthFormat::kUnorm16}) {
    for (const auto func :
         {raster::DepthFunc::kLess, raster::DepthFunc::kLessEqual, raster::DepthFunc::kAlways}) {
      for (const bool write : {true, false}) {
        raster::RasterConfig c;
        c.width = 203;  // tiles cut by the frame's edge
        c.height = 77;
        c.depth_format = format;
        c.depth_func = func;
        c.depth_write = write;
        SCOPED_TRACE(::testing::Message()
                     << "format " << int(format) << " func " << int(func) << " write " << write);
        uint32_t direct_fragments = 0;
        const std::vector<uint64_t> buffered = draw(c, false, nullptr);
        const std::vector<uint64_t> direct = draw(c, true, &direct_fragments);
        EXPECT_GT(direct_fragments, uint32_t(c.width * c.height)) << "overdraw goes direct";
        EXPECT_EQ(buffered, direct);
      }
    }
  }
}

}  // namespace
}  // namespace spectrast::test
