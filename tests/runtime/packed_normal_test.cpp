// runtime/packed_interpolate.h: a pixel's normal from its triangle's three packed (int16) vertex
// normals, made unit by normalize_packed_normal, against long double and against the generic
// normalize_mcu the kernels otherwise take.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "runtime/packed_interpolate.h"

namespace {

using namespace spectrast;
namespace fx = spectral::fixed;

runtime::PackedVertex packed_normal(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double d[3] = {g(rng), g(rng), g(rng)};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  runtime::PackedVertex v{{0, 0, 0}, {0, 0, 0}};
  for (int k = 0; k < 3; ++k) v.normal[k] = int16_t(std::lround(d[k] / len * 32767.0));
  return v;
}

// Q2.30 barycentrics inside the triangle, summing to 2^30.
void inside_weights(std::mt19937_64& rng, int32_t w[3]) {
  std::uniform_int_distribution<int32_t> u(0, 1 << 30);
  int32_t a = u(rng), b = u(rng);
  if (a > b) std::swap(a, b);
  w[0] = a, w[1] = b - a, w[2] = (1 << 30) - b;
}

TEST(PackedNormal, IsUnitWithinNormalizeMcusBoundAndAStepOfIt) {
  std::mt19937_64 rng(41);
  int taken = 0, worst_gap = 0;
  long double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    // Neighbouring normals (a mesh's triangle) most of the time, any three otherwise.
    runtime::PackedVertex v[3] = {packed_normal(rng), packed_normal(rng), packed_normal(rng)};
    if (i % 4 != 0) {
      for (int k = 0; k < 3; ++k) {
        v[1].normal[k] =
            int16_t(std::clamp(v[0].normal[k] + int(rng() % 2001) - 1000, -32767, 32767));
        v[2].normal[k] =
            int16_t(std::clamp(v[0].normal[k] + int(rng() % 2001) - 1000, -32767, 32767));
      }
    }
    const runtime::PackedVertex* corner[3] = {&v[0], &v[1], &v[2]};
    int32_t w[3];
    inside_weights(rng, w);
    fx::Vec3i position, n;
    runtime::interpolate_packed(w, corner, &position, &n);
    fx::Vec3i unit{}, generic = n;
    const long double x = n.x, y = n.y, z = n.z, len = std::sqrt(x * x + y * y + z * z);
    if (!runtime::normalize_packed_normal(n, &unit)) {
      EXPECT_LT(len, 16384.0L + 1) << "a normal at least half a unit long is taken";
      continue;
    }
    ++taken;
    EXPECT_GE(len, 16384.0L);
    ASSERT_TRUE(fx::normalize_mcu(generic));
    for (const auto& [got, want, other] :
         {std::tuple{unit.x, x, generic.x}, std::tuple{unit.y, y, generic.y},
          std::tuple{unit.z, z, generic.z}}) {
      const long double err = std::fabs(got - want / len * 1073741824.0L);
      worst = std::max(worst, err);
      ASSERT_LE(err, 6.0L);
      worst_gap = std::max(worst_gap, std::abs(got - other));
      ASSERT_LE(std::abs(got - other), 1);
    }
  }
  EXPECT_GT(taken, 150000);
  std::printf("normalize_packed_normal: worst %.2f Q2.30 steps, at most %d from normalize_mcu\n",
              double(worst), worst_gap);
}

TEST(PackedNormal, ShortAndZeroNormalsAreLeftToNormalizeMcu) {
  fx::Vec3i unit{};
  EXPECT_FALSE(runtime::normalize_packed_normal({0, 0, 0}, &unit));
  EXPECT_FALSE(runtime::normalize_packed_normal({16383, 0, 0}, &unit));  // under half a unit
  EXPECT_FALSE(runtime::normalize_packed_normal({9000, -9000, 9000}, &unit));
  ASSERT_TRUE(runtime::normalize_packed_normal({16384, 0, 0}, &unit));  // 4 nn = 2^30: y = 2^31
  EXPECT_NEAR(unit.x, 1073741824.0, 6.0);
  ASSERT_TRUE(runtime::normalize_packed_normal({-32768, 0, 0}, &unit));
  EXPECT_NEAR(unit.x, -1073741824.0, 6.0);
  ASSERT_TRUE(runtime::normalize_packed_normal({-32768, -32768, -32768}, &unit));
  EXPECT_NEAR(unit.y, -1073741824.0 / std::sqrt(3.0), 6.0);
}

}  // namespace
