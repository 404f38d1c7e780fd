// The immediate walk's integer depth and weights (raster/immediate_plane.h) against what they
// stand for, computed in double: 2^63 / d, floor(z 2^28), the plane through the vertices' depths
// and the perspective-correct barycentrics E_k / w_k over their sum.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "raster/immediate_plane.h"

namespace spectrast::test {
namespace {

using raster::ImmediatePlane;

TEST(ImmediatePlane, ReciprocalIsWithinItsBoundAndFitsEverywhere) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<uint32_t> any(0x80000000u, 0xffffffffu);
  double worst = 0;
  const auto check = [&](uint32_t d) {
    const double want = std::ldexp(1.0, 63) / double(d);  // below 2^32 for every d > 2^31
    const uint32_t r = raster::detail::reciprocal_q31(d);
    worst = std::max(worst, std::fabs(double(r) - want) / want);
  };
  for (uint32_t top = 0x8000; top <= 0xffff; ++top) {  // both ends of every seed's range
    check(top << 16);
    check(top << 16 | 0xffffu);
  }
  for (int i = 0; i < 200000; ++i) check(any(rng));
  EXPECT_LT(worst, 0x1p-28);
}

TEST(ImmediatePlane, DepthIsTheFloorOfItsFloatIn28Bits) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> z(0.0f, 1.0f);
  for (int i = 0; i < 100000; ++i) {
    const float f = i == 0 ? 1.0f : (i == 1 ? 0.0f : z(rng) * (i % 3 == 0 ? 1e-6f : 1.0f));
    EXPECT_EQ(raster::detail::depth_q28(f), int32_t(std::floor(double(f) * 0x1p28))) << f;
  }
  EXPECT_EQ(raster::detail::depth_q28(-0.5f), 0);
  EXPECT_EQ(raster::detail::depth_q28(3.0f), raster::kImmediateDepthOne);
}

// Triangles of every size, from a pixel to one past the int32 walk, with the depth and 1/w of
// an object seen in perspective (1/w within 2x across each triangle) and, for the depth, any.
TEST(ImmediatePlane, DepthAndWeightsAreThePlaneAndThePerspectiveBarycentrics) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> z(0.0f, 1.0f), inv_w(0.5f, 1.0f), u(0.0f, 1.0f);
  std::uniform_int_distribution<int> bits(8, 40);
  double worst_depth = 0, worst_weight = 0;
  for (int t = 0; t < 20000; ++t) {
    raster::SnappedVertex v[3];
    for (auto& vk : v) vk = {0, 0, z(rng), inv_w(rng)};
    const int64_t area = int64_t{1} << bits(rng) | int64_t(u(rng) * 65535.0f);
    const ImmediatePlane p = ImmediatePlane::from(v, area);
    for (int s = 0; s < 8; ++s) {  // points inside: E_k >= 0, summing to the area
      const double a = u(rng), b = u(rng) * (1.0 - a);
      int64_t e[3];
      e[1] = int64_t(a * double(area));
      e[2] = int64_t(b * double(area));
      e[0] = area - e[1] - e[2];
      const ImmediatePlane::Edges scaled = p.edges(e);
      const double plane = double(v[0].z) + (double(e[1]) * (double(v[1].z) - v[0].z) +
                                             double(e[2]) * (double(v[2].z) - v[0].z)) /
                                                double(area);
      worst_depth = std::max(worst_depth, std::fabs(p.depth(scaled) * 0x1p-28 - plane));
      int32_t w[3];
      p.weights(scaled, w);
      EXPECT_EQ(int64_t{w[0]} + w[1] + w[2], int64_t{1} << 30);
      double sum = 0, want[3];
      for (int k = 0; k < 3; ++k) sum += want[k] = double(e[k]) * v[k].inv_w;
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(w[k], 0);
        worst_weight = std::max(worst_weight, std::fabs(w[k] * 0x1p-30 - want[k] / sum));
      }
    }
  }
  EXPECT_LT(worst_depth, 8 * 0x1p-28);
  EXPECT_LT(worst_weight, 0x1p-26);
}

}  // namespace
}  // namespace spectrast::test
