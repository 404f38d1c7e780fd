// The fixed-point path: its power function and vectors against double precision, and its
// kernels against the float kernels in CIEDE2000, with the bounds stated here.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spectral/fixed/prepare.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

namespace fx = spectral::fixed;

uint64_t d_q62(long double d) {
  return uint64_t(d * 4611686018427387904.0L);
}

TEST(FixedPower, MatchesDoubleWithinFourStepsFromOneToAMillion) {
  for (double n : {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
    for (int e = -60; e <= 0; ++e) {
      for (double m : {1.0, 1.37, 1.9}) {
        const long double d = std::min<long double>(1.0L, m * std::ldexp(1.0L, e));
        const uint64_t dq = d_q62(d);
        const long double dd = (long double)dq / 4611686018427387904.0L;  // the d it was given
        const long double want = std::exp((long double)n * std::log1p(-dd)) * 1073741824.0L;
        const uint32_t got = fx::pow_q30(dq, fx::shininess_q8(n));
        ASSERT_LE(std::fabs((long double)got - want), 4.0L)
            << "n " << n << " d 2^" << e << " x" << m;
      }
    }
  }
}

TEST(FixedPower, MonotoneInShininessAndExactAtTheExtremes) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const uint64_t d = rng() >> (2 + rng() % 60);
    uint32_t previous = uint32_t(fx::kOne30);
    for (double n = 1; n <= 1e6; n *= 1.07) {
      const uint32_t v = fx::pow_q30(d, fx::shininess_q8(n));
      ASSERT_LE(v, previous) << "d " << d << " n " << n;
      previous = v;
    }
  }
  EXPECT_EQ(fx::pow_q30(0, fx::shininess_q8(1e6)), uint32_t(fx::kOne30));  // N.H = 1: the peak
  EXPECT_EQ(fx::pow_q30(fx::kOne62, fx::shininess_q8(1)), 0u);             // cos = 0
  EXPECT_EQ(fx::pow_q30(fx::kOne62 / 2, fx::shininess_q8(1e6)), 0u);       // underflow is zero
  EXPECT_EQ(fx::pow_q30(fx::kOne62 / 2, fx::shininess_q8(1)), uint32_t(fx::kOne30 / 2));
}

TEST(FixedVector, NormalizeMatchesDoubleToOneAndAHalfSteps) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> u(-(int64_t{1} << 40), int64_t{1} << 40);
  for (int i = 0; i < 20000; ++i) {
    const int scale = int(rng() % 40);
    fx::Vec3 v{u(rng) >> scale, u(rng) >> scale, u(rng) >> scale};
    const double x = double(v.x), y = double(v.y), z = double(v.z);
    const double len = std::sqrt(x * x + y * y + z * z);
    if (len == 0) {
      EXPECT_FALSE(fx::normalize(v));
      continue;
    }
    ASSERT_TRUE(fx::normalize(v));
    // Within 1.5 Q2.30 steps of the exact quotient (rounding, plus the pre-shift of large inputs).
    EXPECT_NEAR(double(v.x), x / len * 1073741824.0, 1.5);
    EXPECT_NEAR(double(v.y), y / len * 1073741824.0, 1.5);
  }
  fx::Vec3 zero{0, 0, 0};
  EXPECT_FALSE(fx::normalize(zero));
}

TEST(FixedVector, OneMinusCosHasNoCancellationNearOne) {
  for (double theta : {1e-3, 1e-5, 1e-7}) {
    fx::Vec3 a{0, 0, fx::kOne30};
    fx::Vec3 b{int64_t(std::sin(theta) * fx::kOne30), 0, int64_t(std::cos(theta) * fx::kOne30)};
    ASSERT_TRUE(fx::normalize(b));
    const double d = double(fx::one_minus_cos_q62(a, b)) / 4611686018427387904.0;
    const double want = 2 * std::pow(std::sin(theta / 2), 2);
    EXPECT_NEAR(d / want, 1.0, theta > 1e-6 ? 1e-3 : 0.2) << theta;
  }
}

// The fixed kernels against the float kernels of the same mode, through display RGB.
struct Worst {
  double baked = 0, sampled = 0;
};

Worst fixed_versus_float(const spectral::Material& material,
                         const std::vector<spectral::Light>& lights) {
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  const spectral::Mat3 to_xyz = to_rgb.inverse();
  const double exposure = 1.0;
  Worst worst;
  auto baked_plan = std::make_unique<spectral::FramePlan>();
  auto sampled_plan = std::make_unique<spectral::FramePlan>();
  EXPECT_EQ(baked_plan->build(library().observer(), &material, 1, lights.data(),
                              uint32_t(lights.size()), {spectral::Mode::kBaked, 0}, true),
            spectral::PlanError::kOk);
  EXPECT_EQ(sampled_plan->build(library().observer(), &material, 1, lights.data(),
                                uint32_t(lights.size()), {spectral::Mode::kSampled, 16}, true),
            spectral::PlanError::kOk);
  // Prepare the fixed tables from the same inputs.
  const auto ref = prepare<double>(material, lights, 0);
  auto baked_f = std::make_unique<spectral::BakedMaterial>();
  spectral::bake_material(ref->material, ref->lights, ref->weights, baked_f.get());
  auto baked_x = std::make_unique<fx::BakedMaterial>();
  fx::prepare_baked(*baked_f, to_rgb, exposure, baked_x.get());
  const auto sam = prepare<double>(material, lights, 16);
  auto sampled_x = std::make_unique<fx::SampledMaterial>();
  fx::prepare_sampled(sam->material, sampled_x.get(), sam->weights.count);
  auto weights_x = std::make_unique<fx::SampledLights>();
  fx::prepare_sampled_lights(sam->lights, sam->weights, to_rgb, exposure, weights_x.get());
  fx::Lights lights_x;
  fx::prepare_lights(ref->lights, &lights_x);
  const spectral::Xyz white{0.9505, 1.0, 1.089};
  std::mt19937 rng(8);
  for (int k = 0; k < 3000; ++k) {
    const spectral::ShadingInput<float> in = random_input(rng);
    const fx::ShadingInput fin = fx::to_fixed(in);
    fx::Rgb24 b, s;
    switch (material.model) {
      case spectral::Model::kLambert:
        b = fx::shade_baked<spectral::Model::kLambert, spectral::BakedSpecular::kNone, true>(
            fin, *baked_x, lights_x);
        s = fx::shade_sampled<spectral::Model::kLambert, spectral::SpecularKind::kNone, true>(
            fin, *sampled_x, *weights_x, lights_x);
        break;
      case spectral::Model::kPhong:
        b = fx::shade_baked<spectral::Model::kPhong, spectral::BakedSpecular::kTable, true>(
            fin, *baked_x, lights_x);
        s = fx::shade_sampled<spectral::Model::kPhong, spectral::SpecularKind::kSchlick, true>(
            fin, *sampled_x, *weights_x, lights_x);
        break;
      case spectral::Model::kBlinn:
        b = fx::shade_baked<spectral::Model::kBlinn, spectral::BakedSpecular::kTable, false>(
            fin, *baked_x, lights_x);
        s = fx::shade_sampled<spectral::Model::kBlinn, spectral::SpecularKind::kConductor, false>(
            fin, *sampled_x, *weights_x, lights_x);
        break;
    }
    const spectral::Xyz want_b = baked_plan->shade(0, in), want_s = sampled_plan->shade(0, in);
    worst.baked =
        std::max(worst.baked, delta_e2000(fx::xyz_of(b, to_xyz, exposure), want_b, white));
    worst.sampled =
        std::max(worst.sampled, delta_e2000(fx::xyz_of(s, to_xyz, exposure), want_s, white));
  }
  return worst;
}

// Stated bound for every fixed kernel: within 0.05 CIEDE2000 of its float twin.
constexpr double kFixedBound = 0.05;

TEST(FixedKernels, AgreeWithTheFloatKernelsForEveryModel) {
  for (const auto& [name, m] : one_material_per_model()) {
    const Worst w = fixed_versus_float(m, sun_and_bulb());
    EXPECT_LT(w.baked, kFixedBound) << name;
    EXPECT_LT(w.sampled, kFixedBound) << name;
    std::printf("fixed vs float, %s: baked %.4f, sampled:16 %.4f CIEDE2000 (max)\n", name, w.baked,
                w.sampled);
  }
}

TEST(FixedKernels, SaturateInsteadOfWrapping) {
  spectral::Material white;
  white.kd = spectral::Spectrum::constant(1.0);
  for (double e : {1e-6, 1.0, 1e9}) {
    spectral::Light l;
    l.direction = {0, 0, -1};
    l.spectrum = named("CIE-D65");
    l.irradiance = e;
    const auto ref = prepare<double>(white, {l}, 0);
    spectral::BakedMaterial b;
    spectral::bake_material(ref->material, ref->lights, ref->weights, &b);
    auto x = std::make_unique<fx::BakedMaterial>();
    fx::prepare_baked(b, spectral::rgb_from_xyz(spectral::kSrgb), 1.0, x.get());
    fx::Lights lx;
    fx::prepare_lights(ref->lights, &lx);
    const fx::Rgb24 c =
        fx::shade_baked<spectral::Model::kLambert, spectral::BakedSpecular::kNone, true>(
            fx::to_fixed({{0, 0, 0}, {0, 0, 1}, {0, 0, 3}}), *x, lx);
    if (e > 100) {
      EXPECT_EQ(c.g, INT32_MAX);  // saturated at the top of Q8.24
    } else {
      EXPECT_NEAR(fx::from_fixed(c.g, 24), e, e * 1e-3 + 1e-7);
    }
    EXPECT_GE(c.r, 0);
  }
}

}  // namespace
}  // namespace spectrast::test
