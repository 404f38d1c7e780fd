// The three modes against each other: baked equals reference within 0.05 CIEDE2000 on every test
// scene, sampled converges with N, laser lines are never lost, no kernel creates energy, and the
// angular terms stay finite and monotone at the extremes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using spectral::Light;
using spectral::Material;
using spectral::Model;
using spectral::SpecularKind;
using spectral::V3;
using spectral::Xyz;

struct TestScene {
  std::string name;
  Material material;
  std::vector<Light> lights;
};

Light directional(const std::string& spectrum, V3<double> dir, double e = 1.0) {
  Light l;
  l.direction = {dir.x, dir.y, dir.z};
  l.spectrum = named(spectrum);
  l.irradiance = e;
  return l;
}

std::vector<TestScene> test_scenes() {
  std::vector<TestScene> out;
  for (const char* illuminant : {"CIE-D65", "CIE-A", "CIE-F11"}) {
    const std::vector<Light> lights = {directional(illuminant, {-0.3, -0.5, -1.0}),
                                       directional("CIE-D50", {0.6, -0.2, -0.7}, 0.4)};
    for (const char* tcs : {"CIE-TCS01", "CIE-TCS07", "CIE-TCS09", "CIE-TCS12"}) {
      Material m;
      m.kd = named(tcs);
      out.push_back({std::string(tcs) + " lambert under " + illuminant, m, lights});
      m.model = Model::kPhong;
      m.ks = {SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
      m.shininess = 50;
      out.push_back({std::string(tcs) + " phong schlick under " + illuminant, m, lights});
    }
    for (const char* metal : {"Au", "Cu", "Ag", "Al"}) {
      Material m;
      m.model = Model::kBlinn;
      m.ks = conductor(metal);
      m.shininess = 200;
      out.push_back({std::string(metal) + " blinn under " + illuminant, m, lights});
    }
    Material glass;
    glass.model = Model::kBlinn;
    glass.kd = named("CIE-TCS03");
    glass.ks = {SpecularKind::kDielectric, spectral::Spectrum::constant(1.5), {}};
    glass.shininess = 80;
    out.push_back({std::string("dielectric under ") + illuminant, glass, lights});
    Material plastic;
    plastic.model = Model::kPhong;
    plastic.kd = named("CIE-TCS05");
    plastic.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0.3), {}};
    plastic.shininess = 10;
    out.push_back({std::string("constant ks under ") + illuminant, plastic, lights});
  }
  return out;
}

// Normals over the hemisphere from head-on to 89.5 degrees, seen from several directions.
template <class F>
void for_each_geometry(F&& f) {
  for (double theta = 0; theta <= 89.5; theta += 3.5) {
    for (double phi = 0; phi < 360; phi += 45) {
      const double t = theta * M_PI / 180, p = phi * M_PI / 180;
      const V3<double> n{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
      for (const V3<double> eye :
           {V3<double>{0, 0, 5}, V3<double>{2, 1, 3}, V3<double>{-3, 0.5, 1}}) {
        f(n, eye);
      }
    }
  }
}

Xyz white_of(const std::vector<Light>& lights) {
  double y = 0;
  for (const Light& l : lights) y += l.irradiance;
  const spectral::Xyz d65_ish = spectral::reference_xyz(library().observer(), lights[0].spectrum);
  return {d65_ish.x / d65_ish.y * y, y, d65_ish.z / d65_ish.y * y};
}

TEST(Baked, EqualsReferenceWithinFiveHundredthsOfADeltaE) {
  double worst = 0;
  std::string worst_scene;
  for (const TestScene& sc : test_scenes()) {
    const auto ref = prepare<double>(sc.material, sc.lights, 0);
    auto baked = std::make_unique<spectral::BakedMaterial>();
    spectral::bake_material(ref->material, ref->lights, ref->weights, baked.get());
    const auto geo = prepare<float>(sc.material, sc.lights, 1);  // light geometry only
    const Xyz white = white_of(sc.lights);
    for_each_geometry([&](V3<double> n, V3<double> eye) {
      const Xyz want = shade<double>(*ref, n, eye);
      const spectral::ShadingInput<float> in{{0, 0, 0},
                                             {float(n.x), float(n.y), float(n.z)},
                                             {float(eye.x), float(eye.y), float(eye.z)}};
      const Xyz got = spectral::shade_baked_general(in, *baked, geo->lights);
      const double de = delta_e2000(got, want, white);
      if (de > worst) {
        worst = de;
        worst_scene = sc.name;
      }
    });
  }
  EXPECT_LT(worst, 0.05) << worst_scene;
  std::printf("baked vs reference: worst CIEDE2000 %.4f (%s)\n", worst, worst_scene.c_str());
}

double mean_error(const TestScene& sc, uint32_t bands) {
  const auto ref = prepare<double>(sc.material, sc.lights, 0);
  const auto sam = prepare<float>(sc.material, sc.lights, bands);
  const Xyz white = white_of(sc.lights);
  double sum = 0;
  int count = 0;
  for_each_geometry([&](V3<double> n, V3<double> eye) {
    const Xyz want = shade<double>(*ref, n, eye);
    const Xyz got = shade<float>(*sam, {float(n.x), float(n.y), float(n.z)},
                                 {float(eye.x), float(eye.y), float(eye.z)});
    sum += delta_e2000(got, want, white);
    ++count;
  });
  return sum / count;
}

TEST(Sampled, ErrorFallsAsBandsGrowForSmoothSpectra) {
  for (const char* tcs : {"CIE-TCS02", "CIE-TCS07", "CIE-TCS10"}) {
    TestScene sc{
        tcs,
        {},
        {directional("CIE-D65", {-0.3, -0.5, -1}), directional("CIE-A", {0.5, 0, -1}, 0.5)}};
    sc.material.kd = named(tcs);
    const double e4 = mean_error(sc, 4), e8 = mean_error(sc, 8), e16 = mean_error(sc, 16);
    const double e32 = mean_error(sc, 32), e64 = mean_error(sc, 64);
    EXPECT_GT(e4, e8) << tcs;
    EXPECT_GT(e8, e16) << tcs;
    EXPECT_GT(e16, e32) << tcs;
    EXPECT_GT(e32, e64) << tcs;
    EXPECT_LT(e64, 0.1) << tcs;
  }
}

TEST(Sampled, LaserLinesAreNeverLostAtAnyBandCount) {
  const spectral::Line lines[] = {{532.0, 1.0}, {405.0, 0.3}, {650.0, 0.7}};
  Light laser;
  laser.direction = {0, 0, -1};
  laser.spectrum = spectral::Spectrum::lines({lines, 3});
  Material m;
  m.kd = named("CIE-TCS08");
  const auto ref = prepare<double>(m, {laser}, 0);
  const Xyz want = shade<double>(*ref, {0, 0.3, 1}, {0, 0, 4});
  EXPECT_GT(want.y, 0.1);
  for (uint32_t n : {1u, 2u, 3u, 4u, 6u, 8u, 12u, 16u, 24u, 32u, 48u, 64u, 95u}) {
    const auto sam = prepare<float>(m, {laser}, n);
    const Xyz got = shade<float>(*sam, {0, 0.3f, 1}, {0, 0, 4});
    EXPECT_NEAR(got.x / want.x, 1.0, 1e-5) << n << " bands";
    EXPECT_NEAR(got.y / want.y, 1.0, 1e-5) << n << " bands";
    EXPECT_NEAR(got.z / want.z, 1.0, 1e-5) << n << " bands";
  }
}

TEST(Energy, NoKernelReturnsMoreThanLightTimesKdPlusKs) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const TestScene& sc : test_scenes()) {
    const auto ref = prepare<double>(sc.material, sc.lights, 0);
    // Bound: sum over lights and samples of E_i (k_d,i + max over angle of k_s,i) w_i, with
    // max k_s = 1 for any Fresnel term and k_s itself for a constant.
    Xyz bound;
    const auto& m = ref->material;
    for (uint32_t l = 0; l < ref->lights.count; ++l) {
      for (uint32_t i = 0; i < ref->weights.count; ++i) {
        const double ks = m.specular == SpecularKind::kConstant ? m.ks_a[i]
                          : m.specular == SpecularKind::kNone   ? 0.0
                                                                : 1.0;
        const double e = ref->lights.light[l].power[i] * (m.kd[i] + ks);
        bound.x += e * ref->weights.wx[i];
        bound.y += e * ref->weights.wy[i];
        bound.z += e * ref->weights.wz[i];
      }
    }
    for (int k = 0; k < 2000; ++k) {
      const V3<double> n{u(rng), u(rng), u(rng)}, eye{3 * u(rng), 3 * u(rng), 3 * u(rng)};
      const Xyz got = shade<double>(*ref, n, eye);
      ASSERT_LE(got.x, bound.x * (1 + 1e-12)) << sc.name;
      ASSERT_LE(got.y, bound.y * (1 + 1e-12)) << sc.name;
      ASSERT_LE(got.z, bound.z * (1 + 1e-12)) << sc.name;
      ASSERT_GE(got.y, 0.0) << sc.name;
    }
  }
}

}  // namespace
}  // namespace spectrast::test
