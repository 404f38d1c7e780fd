// The fast fixed-point tier (spectral/fixed/fast_kernels.h): its reciprocal-square-root
// normalisation and its cos^n table against long double, and its kernels against the exact
// tier's, with the bounds the headers state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/fixed_plan.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

namespace fx = spectral::fixed;

TEST(FastVector, NormalizeIsWithinFourStepsOfLongDoubleAtEveryScale) {
  const long double worst =
      worst_normalize_steps([](fx::Vec3i& v) { return fx::normalize_fast(v); }, 11, 4.0L);
  std::printf("normalize_fast: worst %.2f Q2.30 steps\n", double(worst));
}

TEST(FastVector, ReciprocalSquareRootOverTheWholeRange) {
  for (int e = 0; e < 64; ++e) {
    for (long double f : {1.0L, 1.2345L, 1.5L, 1.999L}) {
      const uint64_t v = uint64_t(std::ldexp(f, e));
      if (v == 0 || std::ldexp(f, e) >= 18446744073709551615.0L) continue;
      const fx::Rsqrt r = fx::rsqrt(v);
      const long double got = std::ldexp((long double)r.y, -r.e);
      EXPECT_NEAR(got * std::sqrt((long double)v), 1.0L, 3e-9L) << "v = " << v;
    }
  }
}

// The table's error bound (power_table.h): h^2 / 8 with h = 24 ln 2 / kPowerIntervals, 3.3e-5,
// plus half a Q2.30 step of rounding per node.
constexpr double kPowerBound = 3.4e-5;

TEST(FastPower, TableIsWithinItsBoundFromOneToAMillion) {
  std::mt19937_64 rng(12);
  for (double n : {1.0, 1.5, 2.0, 5.0, 60.0, 1e3, 1e5, 1e6}) {
    auto table = std::make_unique<fx::PowerTable>();
    fx::make_power_table(fx::shininess_q8(n), table.get());
    const double nq = fx::shininess_q8(n) / 256.0;  // the n the table was made for
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      // Half the points uniform in cos, half where the curve is: within 30 / n of 1.
      const double c =
          i % 2 ? double(rng() % 1073741825u) / 1073741824.0
                : std::max(0.0, 1.0 - std::min(1.0, 30.0 / nq) * (rng() % 65536) / 65536.0);
      const int32_t cq = int32_t(std::floor(c * 1073741824.0));
      const double exact = std::pow(cq / 1073741824.0, nq);
      const double got = fx::power_of(*table, cq) / 1073741824.0;
      worst = std::max(worst, std::fabs(got - exact));
    }
    EXPECT_LT(worst, kPowerBound) << "n = " << n;
    EXPECT_EQ(fx::power_of(*table, fx::kOne30), fx::kOne30) << "the peak, n = " << n;
    EXPECT_EQ(fx::power_of(*table, 0), 0) << "n = " << n;
    std::printf("power table, n = %g: worst %.2e\n", n, worst);
  }
}

// The fast tier against the exact tier on the same tables, per model, in CIEDE2000.
double fast_versus_exact(const spectral::Material& material,
                         const std::vector<spectral::Light>& lights) {
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  const spectral::Mat3 to_xyz = to_rgb.inverse();
  auto plan = std::make_unique<spectral::FramePlan>();
  EXPECT_EQ(plan->build(library().observer(), &material, 1, lights.data(), uint32_t(lights.size()),
                        {spectral::Mode::kBaked, 0}, true),
            spectral::PlanError::kOk);
  auto exact = std::make_unique<fx::FixedPlan>();
  auto fast = std::make_unique<fx::FixedPlan>();
  EXPECT_TRUE(exact->build(*plan, to_rgb, 1.0, true, fx::FixedTier::kExact));
  EXPECT_TRUE(fast->build(*plan, to_rgb, 1.0, true, fx::FixedTier::kFast));
  const spectral::Xyz white{0.9505, 1.0, 1.089};
  std::mt19937 rng(13);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const fx::ShadingInput fin = fx::to_fixed(random_input(rng));
    const spectral::Xyz a = fx::xyz_of(exact->shade(0, fin), to_xyz, 1.0);
    const spectral::Xyz b = fx::xyz_of(fast->shade(0, fin), to_xyz, 1.0);
    worst = std::max(worst, delta_e2000(b, a, white));
  }
  return worst;
}

// Stated bound: the fast tier within 0.01 CIEDE2000 of the exact tier for every model, up to a
// shininess of 1e5 (a fifth of the exact tier's own bound against float, fixed_test.cpp).
constexpr double kFastBound = 0.01;

TEST(FastKernels, AgreeWithTheExactTierForEveryModel) {
  std::vector<NamedMaterial> materials = one_material_per_model();
  NamedMaterial mirror = materials.back();  // gold, a tight highlight: where the table's step
  mirror.name = "blinn 1e5";                // matters most
  mirror.material.shininess = 1e5;
  materials.push_back(mirror);
  for (const auto& [name, m] : materials) {
    const double w = fast_versus_exact(m, sun_and_bulb());
    EXPECT_LT(w, kFastBound) << name;
    std::printf("fast vs exact tier, %s: %.5f CIEDE2000 (max)\n", name, w);
  }
}

// The kernel for directional lights only (what the firmware links for such scenes) is the
// general kernel with the light type known: the same bits.
TEST(FastKernels, DirectionalOnlyKernelGivesTheGeneralKernelsBits) {
  const std::vector<spectral::Light> suns = two_suns();
  const spectral::Material m = one_material_per_model().back().material;  // Blinn
  auto plan = std::make_unique<spectral::FramePlan>();
  ASSERT_EQ(plan->build(library().observer(), &m, 1, suns.data(), uint32_t(suns.size()),
                        {spectral::Mode::kBaked, 0}, true),
            spectral::PlanError::kOk);
  auto fast = std::make_unique<fx::FixedPlan>();
  ASSERT_TRUE(
      fast->build(*plan, spectral::rgb_from_xyz(spectral::kSrgb), 1.0, true, fx::FixedTier::kFast));
  ASSERT_EQ(fast->lights().count, 2u);
  const fx::BakedMaterial& baked = fast->baked(0);
  ASSERT_EQ(baked.model, spectral::Model::kBlinn);
  ASSERT_EQ(baked.specular, spectral::BakedSpecular::kTable);
  using spectral::BakedSpecular, spectral::Model;
  expect_same_bits(
      14,
      [&](const spectral::ShadingInput<float>& in) {
        return fx::shade_baked_fast<Model::kBlinn, BakedSpecular::kTable, true>(
            fx::to_fixed(in), baked, fast->power(0), fast->lights());
      },
      [&](const spectral::ShadingInput<float>& in) {
        return fx::shade_baked_fast<Model::kBlinn, BakedSpecular::kTable, true,
                                    fx::LightSet::kDirectional>(fx::to_fixed(in), baked,
                                                                fast->power(0), fast->lights());
      });
}

TEST(FastKernels, SampledPlansHaveNoFastTier) {
  spectral::Material m;
  m.kd = named("CIE-TCS07");
  spectral::Light sun;
  sun.spectrum = named("CIE-D65");
  auto plan = std::make_unique<spectral::FramePlan>();
  ASSERT_EQ(plan->build(library().observer(), &m, 1, &sun, 1, {spectral::Mode::kSampled, 16}, true),
            spectral::PlanError::kOk);
  auto fast = std::make_unique<fx::FixedPlan>();
  EXPECT_FALSE(
      fast->build(*plan, spectral::rgb_from_xyz(spectral::kSrgb), 1.0, true, fx::FixedTier::kFast));
}

}  // namespace
}  // namespace spectrast::test
