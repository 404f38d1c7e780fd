// The angular terms at the extremes, in float and double: shininess 1 to 1e6, the exact mirror
// direction, grazing light and view, L = -V, zero-length normals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "spectral/bake_block.h"
#include "spectral/geometry_terms.h"

namespace spectrast::test {
namespace {

using spectral::LightTerms;
using spectral::Model;
using spectral::V3;

template <class T>
V3<T> unit(double x, double y, double z) {
  const double l = std::sqrt(x * x + y * y + z * z);
  return {T(x / l), T(y / l), T(z / l)};
}

template <class T>
void shininess_sweep() {
  const V3<T> n{0, 0, 1};
  const V3<T> l = unit<T>(0.3, 0, 1);
  const V3<T> v = unit<T>(-0.29, 0.01, 1);  // near the mirror direction
  double previous = 2;
  for (double s : {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
    for (Model m : {Model::kPhong, Model::kBlinn}) {
      const LightTerms t = m == Model::kPhong ? spectral::light_terms<Model::kPhong>(n, l, v, s)
                                              : spectral::light_terms<Model::kBlinn>(n, l, v, s);
      EXPECT_TRUE(std::isfinite(t.specular));
      EXPECT_GE(t.specular, 0.0);
      EXPECT_LE(t.specular, 1.0);
    }
    const double blinn = spectral::light_terms<Model::kBlinn>(n, l, v, s).specular;
    EXPECT_LE(blinn, previous) << s;  // the highlight narrows as n grows
    previous = blinn;
  }
  EXPECT_LT(previous, 1e-9);              // 0.3 degrees off the peak, n = 1e6: e^-23
  const V3<T> off = unit<T>(-0.2, 0, 1);  // 5 degrees off: underflows to exactly zero
  EXPECT_EQ(spectral::light_terms<Model::kBlinn>(n, l, off, 1e6).specular, 0.0);
  EXPECT_GT(spectral::light_terms<Model::kBlinn>(n, l, off, 1.0).specular, 0.9);
}

TEST(Stability, ShininessFromOneToAMillionIsFiniteAndMonotone) {
  shininess_sweep<float>();
  shininess_sweep<double>();
}

// The float kernels' cos^n, one point (geometry_terms.h) and block (bake_block.h), against the
// double one on the same float input: the error budget is
// float's 2^-24 on an exponent below 104, about 2e-5 relative, wherever the result is normal.
TEST(Stability, FloatCosPowerTracksDoubleWithinItsErrorBudget) {
  double worst = 0;
  for (double n : {1.0, 7.5, 60.0, 1e3, 1e4, 1e6}) {
    for (int step = 0; step < 72; ++step) {  // 1 - cos from 1e-9 to 0.87, 8 steps a decade
      const float one_minus = float(std::pow(10.0, -9 + step / 8.0));
      const double want = spectral::pow_from_one_minus(double(one_minus), n);
      const double got = spectral::pow_from_one_minus(one_minus, float(n));
      const double block = spectral::block::pow_from_one_minus(one_minus, float(n));
      if (want < 1e-36) {
        EXPECT_LT(got, 1e-35);
        EXPECT_LT(block, 1e-35);
        continue;
      }
      worst = std::max(worst, std::abs(got - want) / want);
      worst = std::max(worst, std::abs(block - want) / want);
    }
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(spectral::pow_from_one_minus(0.0f, 1e6f), 1.0f);
  EXPECT_EQ(spectral::pow_from_one_minus(1.0f, 1.0f), 0.0f);
  EXPECT_EQ(spectral::block::pow_from_one_minus(0.0f, 1e6f), 1.0f);
  EXPECT_EQ(spectral::block::pow_from_one_minus(1.0f, 1.0f), 0.0f);
}

TEST(Stability, PeakIsExactlyOneAtTheMirrorDirection) {
  const V3<double> n{0, 0, 1}, l{0, 0, 1}, v{0, 0, 1};  // N.H = 1 and R = V exactly
  for (double s : {1.0, 1e3, 1e6}) {
    EXPECT_EQ(spectral::light_terms<Model::kBlinn>(n, l, v, s).specular, 1.0);
    EXPECT_EQ(spectral::light_terms<Model::kPhong>(n, l, v, s).specular, 1.0);
  }
}

TEST(Stability, GrazingLightAndViewStayFinite) {
  for (double c : {1e-7, 1e-5, 1e-3, 1e-2}) {
    const V3<float> n{0, 0, 1};
    const V3<float> l = unit<float>(std::sqrt(1 - c * c), 0, c);
    const V3<float> v = unit<float>(-std::sqrt(1 - c * c), 0, c);
    const LightTerms t = spectral::light_terms<Model::kBlinn>(n, l, v, 50.0);
    EXPECT_TRUE(std::isfinite(t.cos_in) && std::isfinite(t.specular));
    EXPECT_NEAR(t.cos_in, c, 1e-7 + 1e-3 * c);
  }
}

TEST(Stability, LightOppositeTheViewerAndZeroNormalsGiveZero) {
  const V3<double> n{0, 0, 1}, l = unit<double>(0.2, 0, 1);
  const V3<double> v{-l.x, -l.y, -l.z};  // L = -V: no half vector
  EXPECT_EQ(spectral::light_terms<Model::kBlinn>(n, l, v, 10).specular, 0.0);
  V3<double> zero{0, 0, 0};
  EXPECT_FALSE(spectral::normalize(zero));
  V3<float> tiny{1e-30f, 0, 0};
  EXPECT_TRUE(spectral::normalize(tiny) || true);  // either unit or rejected, never NaN
  EXPECT_FALSE(std::isnan(tiny.x));
  // Behind the surface: nothing, specular included.
  const LightTerms behind =
      spectral::light_terms<Model::kPhong>(n, unit<double>(0, 0.3, -1), n, 10);
  EXPECT_EQ(behind.cos_in, 0.0);
  EXPECT_EQ(behind.specular, 0.0);
}

}  // namespace
}  // namespace spectrast::test
