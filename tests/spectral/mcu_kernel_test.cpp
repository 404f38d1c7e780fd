// The microcontroller tier (spectral/fixed/mcu_kernels.h): its reciprocal square root, unit
// vectors and cosines against long double with the bounds mcu_vector.h states, its kernels against
// the exact tier's, its hand-over to the fast kernel past kMcuMaxShininessQ8, and its cosine to
// the half vector.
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

// cos_to_half_vector against long double: N a unit vector exactly as Q2.30 rounds it, H at every
// angle to it and at every length from a grazing mirror angle's 2^-29 to 1 (every bit count, as
// worst_normalize_steps draws them), and at the ends of its reciprocal root's range.
TEST(McuKernels, CosineToTheHalfVectorIsWithinTenSteps) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<long double> u(-1, 1);
  long double worst = 0;
  int positive = 0;
  for (int i = 0; i < 100000; ++i) {
    const long double a[3] = {u(rng), u(rng), u(rng)};
    const long double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const fx::Vec3i n{int32_t(std::lround(a[0] / la * 1073741824.0L)),
                      int32_t(std::lround(a[1] / la * 1073741824.0L)),
                      int32_t(std::lround(a[2] / la * 1073741824.0L))};
    const int bits = 1 + int(rng() % 30);
    const auto component = [&] {
      const int32_t m = int32_t(rng() % (uint64_t{1} << bits));
      return (rng() & 1) ? -m : m;
    };
    const fx::Vec3i h =
        i == 0 ? fx::Vec3i{0, 0, 0} : fx::Vec3i{component(), component(), component()};
    const long double hx = h.x, hy = h.y, hz = h.z, lh = std::sqrt(hx * hx + hy * hy + hz * hz);
    const long double nn =
        std::sqrt((long double)n.x * n.x + (long double)n.y * n.y + (long double)n.z * n.z);
    const long double want =
        lh == 0 ? 0 : (n.x * hx + n.y * hy + n.z * hz) / (lh * nn) * 1073741824.0L;
    const int32_t got = fx::cos_to_half_vector(n, h);
    const long double err = std::fabs(got - std::max(want, 0.0L));
    worst = std::max(worst, err);
    positive += got > 0;
    ASSERT_LE(err, 10.0L) << "H of " << bits << " bits";
  }
  EXPECT_GT(positive, 40000);
  std::printf("cos_to_half_vector: worst %.2f Q2.30 steps\n", double(worst));
}

}  // namespace
}  // namespace spectrast::test
