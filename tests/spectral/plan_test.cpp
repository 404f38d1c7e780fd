// The frame plan leaves out what the scene does not need, and what it leaves out changes nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include <random>

#include "platform/plan_report.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using spectral::FramePlan;
using spectral::Light;
using spectral::Material;
using spectral::Mode;
using spectral::Model;
using spectral::SpecularKind;

struct Scene {
  std::vector<Material> materials;
  std::vector<std::string> names;
  std::vector<Light> lights;
};

Scene mixed_scene() {
  Scene s;
  Material paper;
  paper.kd = named("CIE-TCS01");
  Material dull;  // Blinn with k_s = 0: must run at Lambert cost
  dull.model = Model::kBlinn;
  dull.kd = named("CIE-TCS04");
  dull.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0), {}};
  dull.shininess = 30;
  Material gold;
  gold.model = Model::kBlinn;
  gold.ks = conductor("Au");
  gold.shininess = 200;
  Material plastic;
  plastic.model = Model::kPhong;
  plastic.kd = named("CIE-TCS06");
  plastic.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0.2), {}};
  plastic.shininess = 20;
  Material paint;
  paint.model = Model::kPhong;
  paint.kd = named("CIE-TCS11");
  paint.ks = {SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
  paint.shininess = 50;
  s.materials = {paper, dull, gold, plastic, paint};
  s.names = {"paper", "dull", "gold", "plastic", "paint"};
  Light sun;
  sun.direction = {-0.3, -0.5, -1.0};
  sun.spectrum = named("CIE-D65");
  Light bulb;
  bulb.type = spectral::LightType::kPoint;
  bulb.position = {2, 2, 2};
  bulb.spectrum = spectral::Spectrum::blackbody(2700);
  bulb.irradiance = 3;
  s.lights = {sun, bulb};
  return s;
}

std::unique_ptr<FramePlan> build(const Scene& s, spectral::ModeSpec mode, bool specialize) {
  auto plan = std::make_unique<FramePlan>();
  EXPECT_EQ(plan->build(library().observer(), s.materials.data(), uint32_t(s.materials.size()),
                        s.lights.data(), uint32_t(s.lights.size()), mode, specialize),
            spectral::PlanError::kOk);
  return plan;
}

TEST(FramePlan, ChoosesTheCheapestExactKernel) {
  const Scene s = mixed_scene();
  const auto plan = build(s, {Mode::kBaked, 0}, true);
  EXPECT_EQ(plan->decision(0).kernel_model, Model::kLambert);
  EXPECT_EQ(plan->decision(1).kernel_model, Model::kLambert);  // Blinn, k_s = 0
  EXPECT_EQ(plan->decision(1).kernel_specular, SpecularKind::kNone);
  EXPECT_FALSE(plan->decision(2).diffuse);  // gold: k_d = 0
  EXPECT_EQ(plan->decision(2).kernel_specular, SpecularKind::kConductor);
  EXPECT_EQ(plan->decision(3).kernel_specular, SpecularKind::kConstant);
  const std::string text = platform::explain_plan(*plan, s.names);
  EXPECT_NE(text.find("material dull: lambert; left out: blinn specular (k_s = 0)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("material gold: blinn + conductor k_s (table of"), std::string::npos) << text;
  EXPECT_NE(text.find("left out: diffuse (k_d = 0)"), std::string::npos) << text;
  EXPECT_NE(
      text.find(
          "material plastic: phong + constant k_s (3 coefficients per light); left out: Fresnel"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("no per-sample loop"), std::string::npos) << text;
}

// Sampled mode bakes the bands' sums of the materials without a Fresnel term (and then agrees
// with the per-band kernel: SpecialisedKernelsAgreeWithTheGeneralOne).
TEST(FramePlan, SampledBakesTheBandsOfMaterialsWithoutFresnel) {
  const Scene s = mixed_scene();
  const auto plan = build(s, {Mode::kSampled, 16}, true);
  const bool want[] = {true, true, false, true, false};  // gold: conductor; paint: Schlick
  for (uint32_t m = 0; m < s.materials.size(); ++m) {
    EXPECT_EQ(plan->decision(m).band_sums_baked, want[m]) << s.names[m];
  }
  EXPECT_FALSE(build(s, {Mode::kSampled, 16}, false)->decision(0).band_sums_baked);
  EXPECT_FALSE(build(s, {Mode::kBaked, 0}, true)->decision(0).band_sums_baked);
  const std::string text = platform::explain_plan(*plan, s.names);
  EXPECT_NE(text.find("material plastic: phong + constant k_s (3 coefficients per light); the "
                      "bands' sums done before the frame"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("no per-sample loop"), std::string::npos) << text;  // gold and paint
}

TEST(FramePlan, SpecialisedKernelsAgreeWithTheGeneralOne) {
  const Scene s = mixed_scene();
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  for (const spectral::ModeSpec mode :
       {spectral::ModeSpec{Mode::kReference, 0}, spectral::ModeSpec{Mode::kSampled, 16},
        spectral::ModeSpec{Mode::kBaked, 0}}) {
    const auto fast = build(s, mode, true), general = build(s, mode, false);
    for (uint32_t m = 0; m < s.materials.size(); ++m) {
      for (int k = 0; k < 500; ++k) {
        const spectral::ShadingInput<float> in{
            {u(rng), u(rng), u(rng)}, {u(rng), u(rng), 1 + u(rng)}, {2 * u(rng), 2 * u(rng), 4}};
        const spectral::Xyz a = fast->shade(m, in), b = general->shade(m, in);
        const double scale = 1e-5 * (1 + b.y);
        ASSERT_NEAR(a.x, b.x, scale) << s.names[m];
        ASSERT_NEAR(a.y, b.y, scale) << s.names[m];
        ASSERT_NEAR(a.z, b.z, scale) << s.names[m];
      }
    }
  }
}

TEST(FramePlan, LeavesOutSamplesWithoutLightAndKeepsLines) {
  Scene s = mixed_scene();
  const spectral::Line lines[] = {{532.0, 1.0}, {638.0, 0.5}};
  Light laser;
  laser.direction = {0, 0, -1};
  laser.spectrum = spectral::Spectrum::lines({lines, 2});
  s.lights = {laser};
  for (uint32_t bands : {1u, 16u, 95u}) {
    const auto plan = build(s, {Mode::kSampled, bands}, true);
    EXPECT_EQ(plan->sample_count(), 2u) << bands;  // only the two line wavelengths
    EXPECT_EQ(plan->samples_left_out(), bands);
    EXPECT_EQ(plan->line_count(), 2u);
  }
  const auto reference = build(s, {Mode::kReference, 0}, true);
  EXPECT_EQ(reference->sample_count(), 2u);
  EXPECT_EQ(reference->samples_left_out(), 95u);
}

// No kernel returns more than the light's power times max(k_d + k_s): with directional lights,
// Y <= max over lambda of (k_d + max k_s) times the sum of irradiances (a white Lambertian patch
// head-on has Y = irradiance). Sampled modes integrate the light slightly differently: 5% margin.
TEST(FramePlan, EveryKernelStaysWithinTheEnergyBound) {
  Scene s = mixed_scene();
  s.lights[1].type = spectral::LightType::kDirectional;
  s.lights[1].direction = {0.5, 0.2, -1};
  // max k_d + max k_s by material: TCS01 0.47; TCS04 0.40; gold 0 + 1; TCS06 0.56 + 0.2; TCS11
  // 0.40 + Schlick at grazing 1.
  const double max_reflectance[] = {0.47, 0.40, 1.0, 0.76, 1.40};
  double irradiance = 0;
  for (const Light& l : s.lights) irradiance += l.irradiance;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-1, 1);
  for (const spectral::ModeSpec mode :
       {spectral::ModeSpec{Mode::kReference, 0}, spectral::ModeSpec{Mode::kSampled, 4},
        spectral::ModeSpec{Mode::kSampled, 64}, spectral::ModeSpec{Mode::kBaked, 0}}) {
    for (bool specialize : {true, false}) {
      const auto plan = build(s, mode, specialize);
      const double margin = mode.mode == Mode::kSampled ? 1.05 : 1.0 + 1e-6;
      for (uint32_t m = 0; m < s.materials.size(); ++m) {
        for (int k = 0; k < 2000; ++k) {
          const spectral::ShadingInput<float> in{
              {0, 0, 0}, {u(rng), u(rng), u(rng)}, {3 * u(rng), 3 * u(rng), 3 * u(rng)}};
          const double y = plan->shade(m, in).y;
          ASSERT_LE(y, max_reflectance[m] * irradiance * margin) << s.names[m];
          ASSERT_GE(y, 0.0) << s.names[m];
        }
      }
    }
  }
}

// The block kernels (bake_block.h) against the one-point kernels they vectorise, over every
// material of the mixed scene, blocks of every size, zero normals and the light's own side.
TEST(FramePlan, BlockKernelsAgreeWithTheOnePointKernels) {
  const Scene s = mixed_scene();
  const auto plan = build(s, {Mode::kBaked, 0}, true);
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1, 1);
  double worst = 0;
  for (uint32_t m = 0; m < s.materials.size(); ++m) {
    for (int k = 0; k < 400; ++k) {
      spectral::ShadingBlock in;
      in.count = 1 + k % spectral::kShadingBlock;
      in.ex = 2 * u(rng), in.ey = 2 * u(rng), in.ez = 4;
      for (int i = 0; i < in.count; ++i) {
        in.px[i] = u(rng), in.py[i] = u(rng), in.pz[i] = u(rng);
        const bool zero = i == 3;  // a zero normal shades black in both
        in.nx[i] = zero ? 0 : u(rng), in.ny[i] = zero ? 0 : u(rng);
        in.nz[i] = zero ? 0 : 1 + u(rng);
      }
      spectral::XyzBlock got;
      plan->shade_block(m, in, &got);
      for (int i = 0; i < in.count; ++i) {
        const spectral::Xyz want = plan->shade(m, {{in.px[i], in.py[i], in.pz[i]},
                                                   {in.nx[i], in.ny[i], in.nz[i]},
                                                   {in.ex, in.ey, in.ez}});
        const double tolerance = 2e-5 * (1 + want.y);
        ASSERT_NEAR(got.x[i], want.x, tolerance) << s.names[m] << " lane " << i;
        ASSERT_NEAR(got.y[i], want.y, tolerance) << s.names[m] << " lane " << i;
        ASSERT_NEAR(got.z[i], want.z, tolerance) << s.names[m] << " lane " << i;
        worst = std::max(worst, std::abs(got.y[i] - want.y) / (1 + want.y));
      }
    }
  }
  EXPECT_GT(worst, 0.0);  // the block path computes cos^n its own way, so not bit for bit
}

TEST(FramePlan, RefusesWhatItCannotHold) {
  const Scene s = mixed_scene();
  FramePlan plan;
  EXPECT_EQ(plan.build(library().observer(), s.materials.data(), 33, s.lights.data(), 1,
                       {Mode::kBaked, 0}, true),
            spectral::PlanError::kTooManyMaterials);
  EXPECT_EQ(plan.build(library().observer(), s.materials.data(), 1, s.lights.data(), 1,
                       {Mode::kSampled, 96}, true),
            spectral::PlanError::kBadBands);
  EXPECT_EQ(plan.build(library().observer(), s.materials.data(), 1, s.lights.data(), 1,
                       {Mode::kSampled, 0}, true),
            spectral::PlanError::kBadBands);
}

}  // namespace
}  // namespace spectrast::test
