// A dome light (spectral/dome.h) against numerical integration over the sphere of directions:
// its diffuse term is the closed form exactly, and its specular approximation stays within the
// error stated in docs/accuracy.md, including the stiff cases (n = 10^6, grazing views, a dome
// below the surface's horizon).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "spectral/dome.h"
#include "spectral/fixed/fixed_plan.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using V = spectral::V3<double>;
constexpr double kPi = 3.14159265358979323846;

V unit(V a) {
  const double l = std::sqrt(spectral::dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
V cross(V a, V b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// (1 / pi) times the integral of f(w) over the directions w with n.w > 0 and u.w > 0, in
// spherical coordinates about `pole` (where f peaks), theta in [0, theta_max]: a midpoint rule
// in theta and phi, fine enough that its own error is below 1e-4 of the results compared.
template <class F>
double integrate(V pole, V n, V u, double theta_max, const F& f) {
  const V a = unit(cross(pole, std::fabs(pole.x) < 0.9 ? V{1, 0, 0} : V{0, 1, 0}));
  const V b = cross(pole, a);
  constexpr int kTheta = 400, kPhi = 720;
  double sum = 0;
  for (int i = 0; i < kTheta; ++i) {
    const double th = (i + 0.5) * theta_max / kTheta, st = std::sin(th), ct = std::cos(th);
    double ring = 0;
    for (int j = 0; j < kPhi; ++j) {
      const double ph = (j + 0.5) * 2 * kPi / kPhi;
      const double c = std::cos(ph), s = std::sin(ph);
      const V w{ct * pole.x + st * (c * a.x + s * b.x), ct * pole.y + st * (c * a.y + s * b.y),
                ct * pole.z + st * (c * a.z + s * b.z)};
      if (spectral::dot(n, w) > 0 && spectral::dot(u, w) > 0) ring += f(w);
    }
    sum += ring * st;
  }
  return sum * (theta_max / kTheta) * (2 * kPi / kPhi) / kPi;
}

V random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return unit({g(rng), g(rng), g(rng)});
}

TEST(DomeLight, DiffuseIsTheHemisphereClosedForm) {
  std::mt19937 rng(11);
  for (int k = 0; k < 12; ++k) {
    const V n = random_unit(rng), u = random_unit(rng);
    const double numeric = integrate(n, n, u, kPi / 2, [&](V w) { return spectral::dot(n, w); });
    const spectral::LightTerms t = spectral::dome_terms<spectral::Model::kLambert>(n, u, n, 1.0);
    EXPECT_NEAR(t.cos_in, numeric, 2e-4) << "n.u " << spectral::dot(n, u);
  }
}

// The rendered dome: a white Lambertian surface under a dome of irradiance E has Y = E (1 + n.u)
// / 2 in every mode, against a directional light of irradiance E head-on.
TEST(DomeLight, EveryModeRendersTheClosedForm) {
  spectral::Material white;
  white.kd = spectral::Spectrum::constant(1);
  spectral::Light dome;
  dome.type = spectral::LightType::kDome;
  dome.direction = {0, 0, -1};  // centre towards +z
  dome.spectrum = named("CIE-D65");
  dome.irradiance = 2;
  for (const spectral::ModeSpec mode : {spectral::ModeSpec{spectral::Mode::kReference, 0},
                                        spectral::ModeSpec{spectral::Mode::kSampled, 16},
                                        spectral::ModeSpec{spectral::Mode::kBaked, 0}}) {
    spectral::Light sun = dome;
    sun.type = spectral::LightType::kDirectional;
    spectral::FramePlan plan, head_on;
    ASSERT_EQ(plan.build(library().observer(), &white, 1, &dome, 1, mode, true),
              spectral::PlanError::kOk);
    ASSERT_EQ(head_on.build(library().observer(), &white, 1, &sun, 1, mode, true),
              spectral::PlanError::kOk);
    const double e = head_on.shade(0, {{0, 0, 0}, {0, 0, 1}, {0, 0, 4}}).y;
    for (const double nz : {1.0, 0.5, 0.0, -0.5, -0.99}) {
      const float nx = float(std::sqrt(1 - nz * nz));
      const spectral::Xyz c = plan.shade(0, {{0, 0, 0}, {nx, 0, float(nz)}, {0, 0, 4}});
      EXPECT_NEAR(c.y, e * (1 + double(float(nz))) / 2, 1e-6 * e) << "n.z " << nz;
    }
    spectral::ShadingBlock block;  // the block path (its domes lane by lane)
    block.count = 1;
    block.px[0] = block.py[0] = block.pz[0] = 0;
    block.nx[0] = 0, block.ny[0] = 0.6f, block.nz[0] = 0.8f;
    block.ex = 0, block.ey = 0, block.ez = 4;
    spectral::XyzBlock got;
    plan.shade_block(0, block, &got);
    EXPECT_NEAR(got.y[0], e * (1 + 0.8f) / 2, 1e-6 * e);
  }
}

// The specular approximation against the integral of the lobe (k_s constant: the geometry
// alone; Fresnel taken at n.v is a further approximation, small where k_s varies slowly).
struct LobeCase {
  spectral::Model model;
  double shininess;
};

double exact_lobe(spectral::Model model, double shininess, V n, V u, V v) {
  const double nv = spectral::dot(n, v);
  const V r = {2 * nv * n.x - v.x, 2 * nv * n.y - v.y, 2 * nv * n.z - v.z};
  const double m = model == spectral::Model::kPhong ? shininess : shininess / 4;
  const double theta_max =
      std::min(model == spectral::Model::kPhong ? kPi / 2 : kPi, 14 / std::sqrt(m + 1));
  return integrate(r, n, u, theta_max, [&](V w) {
    if (model == spectral::Model::kPhong) {
      const double c = 2 * spectral::dot(n, w);
      const V rw{c * n.x - w.x, c * n.y - w.y, c * n.z - w.z};
      const double rv = spectral::dot(rw, v);
      return rv > 0 ? std::pow(rv, shininess) : 0.0;
    }
    const V h = unit({w.x + v.x, w.y + v.y, w.z + v.z});
    const double nh = spectral::dot(n, h);
    return nh > 0 ? std::pow(nh, shininess) : 0.0;
  });
}

double approx_lobe(spectral::Model model, double shininess, V n, V u, V v) {
  const spectral::LightTerms t =
      model == spectral::Model::kPhong
          ? spectral::dome_terms<spectral::Model::kPhong>(n, u, v, shininess)
          : spectral::dome_terms<spectral::Model::kBlinn>(n, u, v, shininess);
  return t.specular;
}

TEST(DomeLight, SpecularApproximationIsWithinItsStatedError) {
  // Error relative to the lobe's whole integral seen head-on (2 / (m + 1)): the scale a
  // highlight's brightness is read against, so a lobe cut to nothing by the horizons is no
  // division by 0.
  struct Bound {
    LobeCase c;
    double worst;  // the stated bound (docs/accuracy.md)
  };
  const Bound bounds[] = {
      // Over 200 random cases each, the worst seen was 0.17, 0.12, 0.09 (Phong) and 0.24, 0.11,
      // 0.07 (Blinn): where a horizon crosses the lobe, whose cut the ramp approximates.
      {{spectral::Model::kPhong, 10}, 0.2},   {{spectral::Model::kPhong, 100}, 0.15},
      {{spectral::Model::kPhong, 1000}, 0.1}, {{spectral::Model::kBlinn, 10}, 0.3},
      {{spectral::Model::kBlinn, 100}, 0.15}, {{spectral::Model::kBlinn, 1000}, 0.1},
  };
  std::mt19937 rng(12);
  for (const Bound& b : bounds) {
    const double m = b.c.model == spectral::Model::kPhong ? b.c.shininess : b.c.shininess / 4;
    const double whole = 2 / (m + 1);
    double worst = 0, sum = 0;
    int count = 0;
    for (int k = 0; k < 24; ++k) {
      const V n{0, 0, 1};
      V v = random_unit(rng);
      if (v.z < 0.05) v.z = 0.05 + std::fabs(v.z);  // seen from in front
      v = unit(v);
      const V u = random_unit(rng);
      const double exact = exact_lobe(b.c.model, b.c.shininess, n, u, v);
      const double approx = approx_lobe(b.c.model, b.c.shininess, n, u, v);
      const double err = std::fabs(approx - exact) / whole;
      worst = std::max(worst, err);
      sum += err;
      ++count;
    }
    std::printf("dome specular, %s n = %g: mean %.3f, worst %.3f of the lobe's integral\n",
                b.c.model == spectral::Model::kPhong ? "Phong" : "Blinn", b.c.shininess,
                sum / count, worst);
    EXPECT_LE(worst, b.worst);
  }
}

TEST(DomeLight, StiffCasesStayFiniteAndBounded) {
  const V n{0, 0, 1};
  // n = 10^6: the lobe is 2e-6 of the sky, finite and non-negative.
  for (const spectral::Model model : {spectral::Model::kPhong, spectral::Model::kBlinn}) {
    const double s = approx_lobe(model, 1e6, n, {0, 0, 1}, unit({0.3, 0, 1}));
    EXPECT_TRUE(std::isfinite(s));
    EXPECT_GT(s, 0);
    EXPECT_LE(s, 2 / (1e6 / (model == spectral::Model::kPhong ? 1 : 4) + 1) * (1 + 1e-12));
  }
  // Grazing view: the mirror direction on the horizon keeps half its lobe (the ramp's 1/2; the
  // dome's horizon is the surface's here, so it is one cut).
  const double graze = approx_lobe(spectral::Model::kPhong, 1000, n, {0, 0, 1}, unit({1, 0, 1e-9}));
  EXPECT_NEAR(graze, 2.0 / 1001 * 0.5, 1e-6);
  // A dome wholly below the surface's horizon lights nothing, diffuse or specular.
  const spectral::LightTerms below =
      spectral::dome_terms<spectral::Model::kBlinn>(n, V{0, 0, -1}, unit({0.2, 0, 1}), 50.0);
  EXPECT_EQ(below.cos_in, 0);
  EXPECT_EQ(below.specular, 0);
  // Against the integral in the stiff cases: the grazing view at n = 1000 and a dome whose
  // horizon passes through the mirror direction.
  const V v = unit({1, 0, 0.02});
  const double exact = exact_lobe(spectral::Model::kPhong, 1000, n, {0, 0, 1}, v);
  EXPECT_NEAR(approx_lobe(spectral::Model::kPhong, 1000, n, {0, 0, 1}, v), exact, 0.08 * 2 / 1001);
}

// The block kernels (bake_block.h) take a dome lane by lane among the lights they vectorise:
// within their usual 2e-5 of the one-point kernels, for every model, beside a directional light.
TEST(DomeLight, BlockKernelsTakeDomesAsTheOnePointKernelsDo) {
  spectral::Light sun;
  sun.direction = {-0.3, -0.5, -1};
  sun.spectrum = named("CIE-D65");
  spectral::Light sky = sun;
  sky.type = spectral::LightType::kDome;
  sky.direction = {0.2, -1, -0.3};
  spectral::Light ground = sky;
  ground.direction = {-0.2, 1, 0.3};
  ground.spectrum = named("CIE-A");
  ground.irradiance = 0.3;
  const spectral::Light lights[3] = {sun, sky, ground};
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  for (const auto& [name, material] : one_material_per_model()) {
    spectral::FramePlan plan;
    ASSERT_EQ(plan.build(library().observer(), &material, 1, lights, 3, {spectral::Mode::kBaked, 0},
                         true),
              spectral::PlanError::kOk);
    for (int k = 0; k < 200; ++k) {
      spectral::ShadingBlock in;
      in.count = 1 + k % spectral::kShadingBlock;
      in.ex = 2 * u(rng), in.ey = 2 * u(rng), in.ez = 4;
      for (int i = 0; i < in.count; ++i) {
        in.px[i] = u(rng), in.py[i] = u(rng), in.pz[i] = u(rng);
        in.nx[i] = u(rng), in.ny[i] = u(rng), in.nz[i] = u(rng);
      }
      spectral::XyzBlock got;
      plan.shade_block(0, in, &got);
      for (int i = 0; i < in.count; ++i) {
        const spectral::Xyz want = plan.shade(0, {{in.px[i], in.py[i], in.pz[i]},
                                                  {in.nx[i], in.ny[i], in.nz[i]},
                                                  {in.ex, in.ey, in.ez}});
        const double tolerance = 2e-5 * (1 + want.y);
        ASSERT_NEAR(got.x[i], want.x, tolerance) << name << " lane " << i;
        ASSERT_NEAR(got.y[i], want.y, tolerance) << name << " lane " << i;
        ASSERT_NEAR(got.z[i], want.z, tolerance) << name << " lane " << i;
      }
    }
  }
}

// Every fixed-point tier computes the dome's terms in integers (spectral/fixed/dome_terms.h):
// their colours are baked float's to within the tiers' rounding, for every model, Blinn at n = 1
// (its lobe integral 4, past Q2.30: carried at a quarter with an attenuation of 4) included.
TEST(DomeLight, EveryFixedTierRendersTheFloatDome) {
  namespace fx = spectral::fixed;
  std::vector<NamedMaterial> materials = one_material_per_model();
  NamedMaterial rough = materials.back();
  rough.name = "blinn gold n = 1";
  rough.material.shininess = 1;
  materials.push_back(rough);
  spectral::Light sky;
  sky.type = spectral::LightType::kDome;
  sky.direction = {0.2, -1, -0.3};  // its centre up and a little forward
  sky.spectrum = named("CIE-D65");
  spectral::Light ground = sky;
  ground.direction = {-0.2, 1, 0.3};
  ground.spectrum = named("CIE-A");
  ground.irradiance = 0.3;
  const spectral::Light lights[2] = {sky, ground};
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  for (const auto& [name, m] : materials) {
    spectral::FramePlan plan;
    ASSERT_EQ(plan.build(library().observer(), &m, 1, lights, 2, {spectral::Mode::kBaked, 0}, true),
              spectral::PlanError::kOk);
    for (const fx::FixedTier tier :
         {fx::FixedTier::kExact, fx::FixedTier::kFast, fx::FixedTier::kMcu}) {
      fx::FixedPlan fixed;
      ASSERT_TRUE(fixed.build(plan, to_rgb, 1.0, true, tier));
      std::mt19937 rng(13);
      double worst = 0;
      for (int k = 0; k < 500; ++k) {
        const spectral::ShadingInput<float> in = random_input(rng);
        const spectral::Xyz want = to_rgb * plan.shade(0, in);
        const fx::Rgb24 got = fixed.shade(0, fx::to_fixed(in));
        const double g[3] = {fx::from_fixed(got.r, 24), fx::from_fixed(got.g, 24),
                             fx::from_fixed(got.b, 24)};
        const double w[3] = {want.x, want.y, want.z};
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(g[c] - w[c]));
      }
      // Float's own rounding of the terms (single precision) and the tiers' (the cos^n table,
      // 3.3e-5 of the lobe; Q8.24 steps) against a white of about 1.
      EXPECT_LT(worst, 1e-4) << name << ", tier " << int(tier);
    }
  }
}

}  // namespace
}  // namespace spectrast::test
