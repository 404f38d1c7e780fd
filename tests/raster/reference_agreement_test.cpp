// The tile rasterizer against the scalar reference on 10,000 random triangles: every sample's hit
// count and primitive digest must agree exactly, at 1x and 4x, with a viewport that is not a whole
// number of tiles.
#include <gtest/gtest.h>

#include <random>

#include "tests/raster/harness.h"
#include "tests/raster/reference_raster.h"

namespace spectrast::test {
namespace {

constexpr int32_t kWidth = 203, kHeight = 141;

// Triangle families that stress different parts of the rasterizer.
enum class Family { kLarge, kSmall, kSliver, kFarOutside, kOnGrid, kAxisAligned, kCount };

struct Generator {
  std::mt19937_64 rng;
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  // A random multiple of 1/256: exact subpixel positions, so ties of the fill rule happen.
  float grid(float a, float b, float step) { return std::round(uniform(a, b) / step) * step; }

  void triangle(Family f, raster::WindowVertex out[3]) {
    const float z = uniform(0, 1);
    switch (f) {
      case Family::kLarge:
        for (int i = 0; i < 3; ++i) out[i] = {uniform(-60, 260), uniform(-60, 200), z};
        break;
      case Family::kSmall: {
        const float cx = uniform(0, kWidth), cy = uniform(0, kHeight);
        for (int i = 0; i < 3; ++i) out[i] = {cx + uniform(-3, 3), cy + uniform(-3, 3), z};
        break;
      }
      case Family::kSliver: {  // long and thinner than a subpixel, or nearly collinear
        const float x0 = uniform(-20, 220), y0 = uniform(-20, 160);
        const float x1 = uniform(-20, 220), y1 = uniform(-20, 160);
        const float t = uniform(0, 1), off = uniform(-1.0f / 256, 1.0f / 256);
        out[0] = {x0, y0, z};
        out[1] = {x1, y1, z};
        out[2] = {x0 + t * (x1 - x0) + off, y0 + t * (y1 - y0) - off, z};
        break;
      }
      case Family::kFarOutside:  // vertices thousands of pixels away, inside the guard band
        out[0] = {uniform(0, kWidth), uniform(0, kHeight), z};
        out[1] = {uniform(-8000, 8000), uniform(-8000, 8000), z};
        out[2] = {uniform(-8000, 8000), uniform(-8000, 8000), z};
        break;
      case Family::kOnGrid: {  // pixel centres, pixel edges and 1/256 positions
        const float step = (rng() % 3 == 0) ? 0.5f : (rng() % 2 ? 1.0f : 1.0f / 256);
        for (int i = 0; i < 3; ++i) out[i] = {grid(-10, 213, step), grid(-10, 151, step), z};
        break;
      }
      case Family::kAxisAligned: {  // horizontal and vertical edges on pixel centres/edges
        const float x0 = grid(-5, 208, 0.5f), y0 = grid(-5, 146, 0.5f);
        const float x1 = grid(-5, 208, 0.5f), y1 = grid(-5, 146, 0.5f);
        out[0] = {x0, y0, z};
        out[1] = {x1, y0, z};
        out[2] = {rng() % 2 ? x0 : x1, y1, z};
        break;
      }
      case Family::kCount:
        break;
    }
  }
};

class ReferenceAgreement : public ::testing::TestWithParam<int> {};

TEST_P(ReferenceAgreement, TenThousandRandomTrianglesMatchExactly) {
  const int samples = GetParam();
  TestRasterizer r(counting_config(kWidth, kHeight, samples));
  ASSERT_EQ(r.status(), raster::ConfigError::kOk);
  Generator gen{std::mt19937_64(1234 + samples)};
  constexpr int kFrames = 100, kPerFrame = 100;
  uint64_t compared_hits = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    std::vector<raster::WindowVertex> v;
    std::vector<uint32_t> idx;
    for (int t = 0; t < kPerFrame; ++t) {
      raster::WindowVertex tri[3];
      gen.triangle(static_cast<Family>((frame * kPerFrame + t) % int(Family::kCount)), tri);
      for (int i = 0; i < 3; ++i) {
        idx.push_back(uint32_t(v.size()));
        v.push_back(tri[i]);
      }
    }
    const Hits got = r.count_window(v, idx);
    Hits want(kWidth, kHeight, samples);
    for (uint32_t t = 0; t < kPerFrame; ++t) {
      SubpixelPoint p[3];
      for (int i = 0; i < 3; ++i) p[i] = reference_snap(v[3 * t + i].x, v[3 * t + i].y);
      reference_rasterize(p, kWidth, kHeight, samples,
                          [&](int32_t x, int32_t y, int s) { want.add(x, y, s, t); });
    }
    ASSERT_EQ(r.stats().dropped_capacity, 0u);
    for (size_t i = 0; i < want.count.size(); ++i) {
      ASSERT_EQ(got.count[i], want.count[i]) << "frame " << frame << " sample index " << i;
      ASSERT_EQ(got.prims[i], want.prims[i]) << "frame " << frame << " sample index " << i;
      compared_hits += want.count[i];
    }
  }
  EXPECT_GT(compared_hits, 1000000u);  // the comparison covered real work
}

INSTANTIATE_TEST_SUITE_P(Samples, ReferenceAgreement, ::testing::Values(1, 4));

}  // namespace
}  // namespace spectrast::test
