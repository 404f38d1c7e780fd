// The microcontroller tier (spectral/fixed/mcu_kernels.h): its reciprocal square root, unit
// vectors and cosines against long double with the bounds mcu_vector.h states, its kernels against
// the exact tier's, its hand-over to the fast kernel past kMcuMaxShininessQ8, Blinn's cosine
// without H's normalisation, and the dark-lobe shortcut against the full specular path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "spectral/fixed/fixed_plan.h"
#include "spectral/fixed/mcu_kernels.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

namespace fx = spectral::fixed;

TEST(McuVector, ReciprocalSquareRootIsWithin4e9OverItsRange) {
  long double worst = 0;
  std::mt19937_64 rng(21);
  for (int i = 0; i < 200000; ++i) {
    // Every node interval, and both ends of the range.
    const uint32_t s =
        i == 0 ? (1u << 30) : (i == 1 ? ~0u : uint32_t(1u << 30) + uint32_t(rng() % (3ull << 30)));
    const long double x = s / 4294967296.0L;
    const long double got = fx::rsqrt_mcu(s) / 1073741824.0L;
    worst = std::max(worst, std::fabs(got * std::sqrt(x) - 1));
  }
  EXPECT_LT(worst, 4e-9L);
  std::printf("rsqrt_mcu: worst relative error %.2e\n", double(worst));
}

TEST(McuVector, NormalizeIsWithinSixStepsOfLongDoubleAtEveryScale) {
  const long double worst =
      worst_normalize_steps([](fx::Vec3i& v) { return fx::normalize_mcu(v); }, 22, 6.0L);
  fx::Vec3i axis{0, 0, 5};  // x = 1/4 exactly: the start value 2^31, the largest factor
  ASSERT_TRUE(fx::normalize_mcu(axis));
  EXPECT_NEAR(axis.z, 1073741824.0, 6.0);
  std::printf("normalize_mcu: worst %.2f Q2.30 steps\n", double(worst));
}

TEST(McuVector, CosinesAreWithinEightStepsAndClamped) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<long double> u(-1, 1);
  long double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    long double a[3] = {u(rng), u(rng), u(rng)}, b[3] = {u(rng), u(rng), u(rng)};
    const long double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const long double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    fx::Vec3i qa, qb;
    int32_t* pa[3] = {&qa.x, &qa.y, &qa.z};
    int32_t* pb[3] = {&qb.x, &qb.y, &qb.z};
    for (int k = 0; k < 3; ++k) {
      *pa[k] = int32_t(std::lround(a[k] / la * 1073741824.0L));
      *pb[k] = int32_t(std::lround(b[k] / lb * 1073741824.0L));
    }
    const long double want = (long double)qa.x * qb.x + (long double)qa.y * qb.y +
                             (long double)qa.z * qb.z;  // of the quantised vectors, Q4.60
    const long double err = std::fabs(fx::dot_mcu(qa, qb) - want / 1073741824.0L);
    worst = std::max(worst, err);
    ASSERT_LE(err, 8.0L);
  }
  const fx::Vec3i up{0, 0, fx::kOne30}, past{0, 0, fx::kOne30 + 64};
  EXPECT_EQ(fx::dot_mcu(up, past), fx::kOne30);  // rounding past 1 is clamped to 1
  EXPECT_EQ(fx::dot_mcu(up, fx::Vec3i{0, 0, -fx::kOne30 - 64}), -fx::kOne30);
  std::printf("dot_mcu: worst %.2f Q2.30 steps\n", double(worst));
}

struct TierPlans {
  std::unique_ptr<spectral::FramePlan> plan;
  std::unique_ptr<fx::FixedPlan> exact, fast, mcu;
};
TierPlans tier_plans(const spectral::Material& material,
                     const std::vector<spectral::Light>& lights) {
  TierPlans p;
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  p.plan = std::make_unique<spectral::FramePlan>();
  EXPECT_EQ(p.plan->build(library().observer(), &material, 1, lights.data(),
                          uint32_t(lights.size()), {spectral::Mode::kBaked, 0}, true),
            spectral::PlanError::kOk);
  p.exact = std::make_unique<fx::FixedPlan>();
  p.fast = std::make_unique<fx::FixedPlan>();
  p.mcu = std::make_unique<fx::FixedPlan>();
  EXPECT_TRUE(p.exact->build(*p.plan, to_rgb, 1.0, true, fx::FixedTier::kExact));
  EXPECT_TRUE(p.fast->build(*p.plan, to_rgb, 1.0, true, fx::FixedTier::kFast));
  EXPECT_TRUE(p.mcu->build(*p.plan, to_rgb, 1.0, true, fx::FixedTier::kMcu));
  return p;
}

// Stated bound: within 0.01 CIEDE2000 of the exact tier for every model up to the tier's
// shininess limit, as the fast tier is (fast_kernel_test.cpp).
constexpr double kMcuBound = 0.01;

// The colour sums' saturating add at the int32 ends, against the int64 sum clamped.
TEST(McuLightSum, AddSaturatingHoldsAtTheInt32Ends) {
  const int32_t edge[] = {INT32_MIN, INT32_MIN + 1, -(1 << 30),    -1,       0,
                          1,         1 << 30,       INT32_MAX - 1, INT32_MAX};
  for (int32_t a : edge) {
    for (int32_t b : edge) {
      const int64_t wide = int64_t{a} + b;
      const int64_t want = std::clamp<int64_t>(wide, INT32_MIN, INT32_MAX);
      EXPECT_EQ(fx::add_saturating(a, b), want) << a << " + " << b;
    }
  }
}

TEST(McuKernels, AgreeWithTheExactTierForEveryModel) {
  std::vector<NamedMaterial> materials = one_material_per_model();
  NamedMaterial sharp = materials.back();  // gold: a tight highlight, at the tier's limit
  sharp.name = "blinn 1024";
  sharp.material.shininess = 1024;
  materials.push_back(sharp);
  const spectral::Mat3 to_xyz = spectral::rgb_from_xyz(spectral::kSrgb).inverse();
  const spectral::Xyz white{0.9505, 1.0, 1.089};
  for (const auto& [name, m] : materials) {
    const TierPlans p = tier_plans(m, sun_and_bulb());
    std::mt19937 rng(24);
    double worst = 0;
    int lit = 0;
    for (int k = 0; k < 5000; ++k) {
      const fx::ShadingInput in = fx::to_fixed(random_input(rng));
      const spectral::Xyz a = fx::xyz_of(p.exact->shade(0, in), to_xyz, 1.0);
      const spectral::Xyz b = fx::xyz_of(p.mcu->shade(0, in), to_xyz, 1.0);
      worst = std::max(worst, delta_e2000(b, a, white));
      lit += a.y > 0;
    }
    EXPECT_LT(worst, kMcuBound) << name;
    EXPECT_GT(lit, 100) << name;  // a metal lights only its highlight
    std::printf("mcu vs exact tier, %s: %.5f CIEDE2000 (max)\n", name, worst);
  }
}

// Past the limit the tier is the fast kernel on the same inputs: the fast tier's bits.
TEST(McuKernels, MaterialsSharperThanTheLimitTakeTheFastKernel) {
  spectral::Material m = one_material_per_model().back().material;
  m.shininess = 1e5;
  ASSERT_GT(fx::shininess_q8(m.shininess), fx::kMcuMaxShininessQ8);
  const TierPlans p = tier_plans(m, sun_and_bulb());
  std::mt19937 rng(25);
  for (int k = 0; k < 2000; ++k) {
    const fx::ShadingInput in = fx::to_fixed(random_input(rng));
    const fx::Rgb24 a = p.fast->shade(0, in), b = p.mcu->shade(0, in);
    ASSERT_EQ(a.r, b.r);
    ASSERT_EQ(a.g, b.g);
    ASSERT_EQ(a.b, b.b);
  }
}

// The directional-only variant (what the firmware links for such scenes): the same bits.
TEST(McuKernels, DirectionalOnlyKernelGivesTheGeneralKernelsBits) {
  const TierPlans p = tier_plans(one_material_per_model().back().material, two_suns());
  const fx::BakedMaterial& baked = p.mcu->baked(0);
  ASSERT_EQ(baked.specular, spectral::BakedSpecular::kTable);
  using spectral::BakedSpecular, spectral::Model;
  expect_same_bits(
      26,
      [&](const spectral::ShadingInput<float>& in) {
        return fx::shade_baked_mcu<Model::kBlinn, BakedSpecular::kTable, true>(
            fx::mcu_input(fx::to_fixed(in)), baked, p.mcu->power(0), p.mcu->lights());
      },
      [&](const spectral::ShadingInput<float>& in) {
        return fx::shade_baked_mcu<Model::kBlinn, BakedSpecular::kTable, true,
                                   fx::LightSet::kDirectional>(
            fx::mcu_input(fx::to_fixed(in)), baked, p.mcu->power(0), p.mcu->lights());
      });
}

// Blinn's cosine from N.H and |H|^2 (blinn_cos_mcu) against long double N.H / |H| of the same
// integer vectors: within the 12 steps mcu_kernels.h states at every length of H, down to the
// grazing mirror angle's short L + V, clamped to 1, and 0 for N.H <= 0 and H = 0.
TEST(McuKernels, BlinnCosineIsWithinTwelveStepsAtEveryLengthOfH) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1, 1), exponent(-13, 0.2);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    fx::Vec3i n{int32_t(std::lround(u(rng) * 1e9)), int32_t(std::lround(u(rng) * 1e9)),
                int32_t(std::lround(u(rng) * 1e9))};
    if (!fx::normalize_mcu(n)) continue;
    // H near N (where the lobe is lit) half of the time, anywhere otherwise, at 2^-13 .. 1.15.
    const double len = std::exp2(exponent(rng)) * 1073741824.0, spread = i % 2 ? 0.05 : 1.0;
    double d[3] = {n.x / 1073741824.0 + spread * u(rng), n.y / 1073741824.0 + spread * u(rng),
                   n.z / 1073741824.0 + spread * u(rng)};
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const fx::Vec3i h{int32_t(std::lround(len * d[0] / dl)), int32_t(std::lround(len * d[1] / dl)),
                      int32_t(std::lround(len * d[2] / dl))};
    const long double nh = (long double)n.x * h.x + (long double)n.y * h.y + (long double)n.z * h.z;
    const long double hl =
        std::sqrt((long double)h.x * h.x + (long double)h.y * h.y + (long double)h.z * h.z);
    const int32_t got = fx::blinn_cos_mcu(fx::half_products(n, h));
    if (nh <= 0 || hl == 0) {
      ASSERT_EQ(got, 0);
      continue;
    }
    const long double want = std::min<long double>(nh / hl, 1073741824.0L);
    const double err = double(std::fabs(got - want));
    worst = std::max(worst, err);
    ASSERT_LE(err, 12.0) << "|H| = " << double(hl) / 1073741824.0;
  }
  EXPECT_EQ(fx::blinn_cos_mcu(fx::half_products({1 << 30, 0, 0}, {0, 0, 0})), 0);
  EXPECT_EQ(fx::blinn_cos_mcu(fx::half_products({1 << 30, 0, 0}, {-5, 3, 0})), 0);
  // An N a few steps longer than unit (normalize_mcu's error) along H: clamped to 1.
  EXPECT_EQ(fx::blinn_cos_mcu(fx::half_products({(1 << 30) + 64, 0, 0}, {1 << 29, 0, 0})),
            1 << 30);
  std::printf("worst %.2f steps\n", worst);
}

// blinn_lobe_is_dark skips the cosine only where the full path (blinn_cos_mcu and the table)
// gives 0: checked on half vectors at every angle and scale, and densely around each table's
// threshold lo, where a bound taken the wrong way would show. It must also take most of the dark
// cases, or it saves nothing.
TEST(McuKernels, DarkLobeShortcutOnlyWhereTheFullPathIsDark) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1, 1), scale(0.05, 1.0);
  const auto unit = [&](double x, double y, double z) {
    fx::Vec3i v{int32_t(std::lround(x * 1e9)), int32_t(std::lround(y * 1e9)),
                int32_t(std::lround(z * 1e9))};
    EXPECT_TRUE(fx::normalize_mcu(v));
    return v;
  };
  for (const double shininess : {1.0, 8.0, 60.0, 1000.0}) {
    fx::PowerTable power;
    fx::make_power_table(uint32_t(shininess * 256), &power);
    const double lo = power.lo / 1073741824.0;
    int dark = 0, skipped = 0;
    for (int i = 0; i < 40000; ++i) {
      const fx::Vec3i n = unit(u(rng), u(rng), u(rng));
      // H at a cosine with N either anywhere or within 3000 steps of lo, at any length.
      const double cos_h =
          i % 2 == 0 ? u(rng) : std::clamp(lo + u(rng) * 3000 / 1073741824.0, -1.0, 1.0);
      double p[3] = {u(rng), u(rng), u(rng)};
      const double nn[3] = {n.x / 1073741824.0, n.y / 1073741824.0, n.z / 1073741824.0};
      const double along = p[0] * nn[0] + p[1] * nn[1] + p[2] * nn[2];
      for (int k = 0; k < 3; ++k) p[k] -= along * nn[k];
      const double lp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      const double sin_h = std::sqrt(1 - cos_h * cos_h), len = scale(rng) * 1073741824.0;
      fx::Vec3i h;
      int32_t* hk[3] = {&h.x, &h.y, &h.z};
      for (int k = 0; k < 3; ++k)
        *hk[k] = int32_t(std::lround(len * (cos_h * nn[k] + sin_h * p[k] / lp)));
      const fx::HalfProducts products = fx::half_products(n, h);
      const int32_t ch = fx::blinn_cos_mcu(products);
      const int32_t full = ch > 0 ? fx::power_of(power, ch) : 0;
      const bool skip = fx::blinn_lobe_is_dark(products, power);
      if (skip) {
        ASSERT_EQ(full, 0) << "n = " << shininess << ", cos " << cos_h;
      }
      dark += full == 0;
      skipped += skip;
    }
    // Near lo a third of the samples lie inside the margin, which the shortcut leaves to the full
    // path; n = 1 has lo = 2^-24, below the margin, so nothing is skipped there.
    if (shininess > 1) {
      EXPECT_GT(skipped, dark * 3 / 4) << "n = " << shininess;
    } else {
      EXPECT_EQ(skipped, 0);
    }
    std::printf("n = %g: %d of %d dark lobes skipped\n", shininess, skipped, dark);
  }
}

}  // namespace
}  // namespace spectrast::test
