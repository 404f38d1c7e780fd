// Depth functions and writes, both depth formats, 4x coverage and resolve, shading rates.
#include <gtest/gtest.h>

#include "tests/raster/harness.h"

namespace spectrast::test {
namespace {

struct IdShader {
  using Color = float;
  Color clear_color() const { return -1.0f; }
  Color shade(const raster::Fragment& f) const { return float(f.prim); }
  Color resolve(const Color* s, int n) const {
    float sum = 0;
    for (int i = 0; i < n; ++i) sum += s[i];
    return sum / n;
  }
};

struct Frame {
  int32_t width;
  std::vector<float>* px;
  void store(int32_t x, int32_t y, const float& c) { (*px)[size_t(y) * width + x] = c; }
};

// Two full-viewport triangle pairs: prim 0-1 at depth z0, prim 2-3 at z1, drawn in that order.
std::vector<float> draw_two_layers(raster::RasterConfig c, float z0, float z1) {
  TestRasterizer r(c);
  const float w = float(c.width), h = float(c.height);
  const std::vector<raster::WindowVertex> v = {{0, 0, z0}, {w, 0, z0}, {w, h, z0}, {0, h, z0},
                                               {0, 0, z1}, {w, 0, z1}, {w, h, z1}, {0, h, z1}};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  r.rasterizer().begin_frame();
  r.rasterizer().submit_window(v.data(), 8, idx.data(), 4, 0);
  std::vector<float> px(size_t(c.width) * c.height, -2.0f);
  Frame f{c.width, &px};
  r.render(IdShader{}, f);
  return px;
}

raster::RasterConfig depth_config(raster::DepthFunc func, bool write, raster::DepthFormat fmt) {
  raster::RasterConfig c;
  c.width = 37;
  c.height = 21;
  c.depth_func = func;
  c.depth_write = write;
  c.depth_format = fmt;
  return c;
}

bool all_from_layer(const std::vector<float>& px, int layer) {
  for (float p : px) {
    if (p < 2 * layer || p > 2 * layer + 1) return false;
  }
  return true;
}

class DepthFormats : public ::testing::TestWithParam<raster::DepthFormat> {};

TEST_P(DepthFormats, LessKeepsTheNearerAndRejectsTies) {
  const auto fmt = GetParam();
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, true, fmt), 0.3f, 0.6f), 0));
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, true, fmt), 0.6f, 0.3f), 1));
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, true, fmt), 0.5f, 0.5f), 0));
}

TEST_P(DepthFormats, LessEqualLetsTiesThrough) {
  const auto fmt = GetParam();
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLessEqual, true, fmt), 0.5f, 0.5f), 1));
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLessEqual, true, fmt), 0.4f, 0.5f), 0));
}

TEST_P(DepthFormats, AlwaysDrawsInSubmissionOrder) {
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kAlways, true, GetParam()), 0.3f, 0.9f), 1));
}

TEST_P(DepthFormats, WritesOffLeaveTheClearDepth) {
  // Without writes, the far layer still passes against the clear depth of 1.
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, false, GetParam()), 0.3f, 0.6f), 1));
}

INSTANTIATE_TEST_SUITE_P(Formats, DepthFormats,
                         ::testing::Values(raster::DepthFormat::kUnorm16,
                                           raster::DepthFormat::kFloat32));

TEST(Depth, Unorm16QuantisesButFloat32Resolves) {
  // 1e-6 apart: the same 16-bit code (a tie under kLess), distinct as float.
  const float a = 0.5f, b = 0.5f + 1e-6f;
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, true, raster::DepthFormat::kUnorm16),
                      b, a),
      0));
  EXPECT_TRUE(all_from_layer(
      draw_two_layers(depth_config(raster::DepthFunc::kLess, true, raster::DepthFormat::kFloat32),
                      b, a),
      1));
}

TEST(Msaa, HalfPlaneCoverageResolvesToSampleFractions) {
  // A band between vertical edges at x = 10.5 and x = 20 + 7/16. The 4x pattern puts a pixel's
  // sample columns at -6, -2, 2 and 6 sixteenths from its centre, so each edge pixel has exactly
  // two samples inside: 10.625 and 10.875 in pixel 10, 20.125 and 20.375 in pixel 20.
  raster::RasterConfig c;
  c.width = 32;
  c.height = 8;
  c.samples = 4;
  c.depth_func = raster::DepthFunc::kAlways;
  TestRasterizer r(c);
  const float x1 = 20.0f + 7.0f / 16;
  const std::vector<raster::WindowVertex> v = {
      {10.5f, -1, 0.5f}, {x1, -1, 0.5f}, {x1, 9, 0.5f}, {10.5f, 9, 0.5f}};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  r.rasterizer().begin_frame();
  r.rasterizer().submit_window(v.data(), 4, idx.data(), 2, 0);
  // Shade 1 on the band and clear to 0: the resolved value is the covered fraction.
  struct Ones : IdShader {
    Color shade(const raster::Fragment&) const { return 1.0f; }
    Color clear_color() const { return 0.0f; }
  };
  std::vector<float> px(32 * 8);
  Frame f{32, &px};
  r.render(Ones{}, f);
  for (int y = 0; y < 8; ++y) {
    EXPECT_FLOAT_EQ(px[y * 32 + 10], 0.5f);
    for (int x = 11; x < 20; ++x) EXPECT_FLOAT_EQ(px[y * 32 + x], 1.0f);
    EXPECT_FLOAT_EQ(px[y * 32 + 20], 0.5f);
    EXPECT_FLOAT_EQ(px[y * 32 + 9], 0.0f);
    EXPECT_FLOAT_EQ(px[y * 32 + 21], 0.0f);
  }
}

TEST(Msaa, ShadingRatePerPixelShadesOncePerCoveredPixel) {
  for (auto rate : {raster::ShadingRate::kPerPixel, raster::ShadingRate::kPerSample}) {
    raster::RasterConfig c = counting_config(40, 30, 4);
    c.shading_rate = rate;
    TestRasterizer r(c);
    const Hits h = r.count_window({{2, 2, 0.5f}, {38, 3, 0.5f}, {20, 28, 0.5f}}, {0, 1, 2});
    size_t shaded = 0, pixels_hit = 0;
    for (int32_t y = 0; y < 30; ++y) {
      for (int32_t x = 0; x < 40; ++x) {
        size_t here = 0;
        for (int s = 0; s < 4; ++s) here += h.count[h.index(x, y, s)];
        shaded += here;
        pixels_hit += here > 0;
      }
    }
    if (rate == raster::ShadingRate::kPerPixel) {
      EXPECT_EQ(shaded, pixels_hit);
    } else {
      EXPECT_GT(shaded, 3 * pixels_hit);
    }
  }
}

}  // namespace
}  // namespace spectrast::test
