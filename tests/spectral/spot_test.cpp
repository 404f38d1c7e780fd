// A spot light is its point light times KHR_lights_punctual's cone factor (spectral/spot.h), in
// every mode and fixed-point tier: exactly the point light within the inner cone, exactly black
// past the outer, and between them the point light times t^2 with t computed here in double from
// the geometry alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spectral/fixed/fixed_plan.h"
#include "spectral/frame_plan.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

namespace fx = spectral::fixed;

constexpr double kInnerDeg = 10, kOuterDeg = 30;
const spectral::Vec3 kAt{0.2, -0.1, 3}, kAxis{0.1, 0.05, -1};

spectral::Light point_light() {
  spectral::Light l;
  l.type = spectral::LightType::kPoint;
  l.position = kAt;
  l.spectrum = named("CIE-A");
  l.irradiance = 5;
  return l;
}
spectral::Light spot_light() {
  spectral::Light l = point_light();
  l.type = spectral::LightType::kSpot;
  l.direction = kAxis;
  const double rad = 3.14159265358979323846 / 180;
  l.cos_inner = std::cos(kInnerDeg * rad);
  l.cos_outer = std::cos(kOuterDeg * rad);
  return l;
}

// The cone at p from its definition: t = (cos angle - cos outer) / (cos inner - cos outer) for
// the angle off the axis, before its clamp to [0, 1]; the factor is the clamped t squared.
double cone_t(double px, double py, double pz, spectral::Vec3 at = kAt) {
  const double dx = px - at.x, dy = py - at.y, dz = pz - at.z;
  const double ax = kAxis.x, ay = kAxis.y, az = kAxis.z;
  const double c = (dx * ax + dy * ay + dz * az) / (std::sqrt(dx * dx + dy * dy + dz * dz) *
                                                    std::sqrt(ax * ax + ay * ay + az * az));
  const double rad = 3.14159265358979323846 / 180;
  const double t =
      (c - std::cos(kOuterDeg * rad)) / (std::cos(kInnerDeg * rad) - std::cos(kOuterDeg * rad));
  return t;
}

// Where the renderer's rounding could take a point to the other side of a cone's edge, the
// point counts as in the falloff (compared with a tolerance), not as inside or outside.
enum class Zone { kInside, kFalloff, kOutside };
Zone zone_of(double t) {
  return t > 1 + 1e-4 ? Zone::kInside : (t < -1e-4 ? Zone::kOutside : Zone::kFalloff);
}
double factor_of(double t) {
  const double c = std::clamp(t, 0.0, 1.0);
  return c * c;
}

// Points of a patch below the light: inside the inner cone, in the falloff and past the outer.
spectral::ShadingInput<float> point_below(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  const float px = 2.2f * u(rng), py = 2.2f * u(rng);
  return {{px, py, 0}, {0.3f * u(rng), 0.3f * u(rng), 1}, {0.5f * u(rng), 0.5f * u(rng), 4}};
}

std::unique_ptr<spectral::FramePlan> plan_for(const spectral::Material& m,
                                              const spectral::Light& light,
                                              spectral::ModeSpec mode) {
  auto plan = std::make_unique<spectral::FramePlan>();
  EXPECT_EQ(plan->build(library().observer(), &m, 1, &light, 1, mode, true),
            spectral::PlanError::kOk);
  return plan;
}

struct Seen {
  int inside = 0, falloff = 0, outside = 0;
};
void count(Zone z, Seen* seen) {
  (z == Zone::kInside ? seen->inside : z == Zone::kOutside ? seen->outside : seen->falloff) += 1;
}

TEST(SpotLight, IsItsPointLightTimesTheConeInEveryFloatMode) {
  for (const auto& [name, m] : one_material_per_model()) {
    for (const spectral::ModeSpec mode : {spectral::ModeSpec{spectral::Mode::kReference, 0},
                                          spectral::ModeSpec{spectral::Mode::kSampled, 16},
                                          spectral::ModeSpec{spectral::Mode::kBaked, 0}}) {
      const auto point = plan_for(m, point_light(), mode);
      const auto spot = plan_for(m, spot_light(), mode);
      std::mt19937 rng(5);
      Seen seen;
      for (int k = 0; k < 2000; ++k) {
        const spectral::ShadingInput<float> in = point_below(rng);
        const double t = cone_t(in.position.x, in.position.y, in.position.z), f = factor_of(t);
        const Zone z = zone_of(t);
        count(z, &seen);
        const spectral::Xyz p = point->shade(0, in), s = spot->shade(0, in);
        if (z == Zone::kInside) {
          ASSERT_EQ(s.y, p.y) << name << " inside the inner cone";
        } else if (z == Zone::kOutside) {
          ASSERT_EQ(s.y, 0.0) << name << " past the outer cone";
        } else {
          ASSERT_NEAR(s.y, p.y * f, 2e-5 * p.y + 1e-9) << name << " factor " << f;
        }
      }
      EXPECT_GT(seen.inside, 50);
      EXPECT_GT(seen.falloff, 200);
      EXPECT_GT(seen.outside, 200);
    }
  }
}

TEST(SpotLight, BlockKernelsGiveTheOnePointKernelsBits) {
  for (const auto& [name, m] : one_material_per_model()) {
    const auto plan = plan_for(m, spot_light(), {spectral::Mode::kBaked, 0});
    std::mt19937 rng(6);
    for (int k = 0; k < 200; ++k) {
      spectral::ShadingBlock block;
      block.count = spectral::kShadingBlock;
      block.ex = 0.1f, block.ey = -0.2f, block.ez = 4;
      for (int i = 0; i < block.count; ++i) {
        const spectral::ShadingInput<float> in = point_below(rng);
        block.px[i] = in.position.x, block.py[i] = in.position.y, block.pz[i] = in.position.z;
        block.nx[i] = in.normal.x, block.ny[i] = in.normal.y, block.nz[i] = in.normal.z;
      }
      spectral::XyzBlock got;
      plan->shade_block(0, block, &got);
      // Lambert's block kernel is the one-point kernel's arithmetic lane by lane; the specular
      // models compute cos^n their own way (plan_test.cpp), so those agree to a tolerance.
      const bool exact = m.model == spectral::Model::kLambert;
      for (int i = 0; i < block.count; ++i) {
        const spectral::Xyz want = plan->shade(0, {{block.px[i], block.py[i], block.pz[i]},
                                                   {block.nx[i], block.ny[i], block.nz[i]},
                                                   {block.ex, block.ey, block.ez}});
        if (exact) {
          ASSERT_EQ(got.y[i], float(want.y)) << name << " lane " << i;
        } else {
          ASSERT_NEAR(got.y[i], want.y, 2e-5 * (1 + want.y)) << name << " lane " << i;
        }
      }
    }
  }
}

TEST(SpotLight, IsItsPointLightTimesTheConeInEveryFixedTier) {
  const spectral::Mat3 to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  for (const auto& [name, m] : one_material_per_model()) {
    const auto point_plan = plan_for(m, point_light(), {spectral::Mode::kBaked, 0});
    const auto spot_plan = plan_for(m, spot_light(), {spectral::Mode::kBaked, 0});
    for (const fx::FixedTier tier :
         {fx::FixedTier::kExact, fx::FixedTier::kFast, fx::FixedTier::kMcu}) {
      fx::FixedPlan point, spot;
      ASSERT_TRUE(point.build(*point_plan, to_rgb, 1.0, true, tier));
      ASSERT_TRUE(spot.build(*spot_plan, to_rgb, 1.0, true, tier));
      std::mt19937 rng(7);
      for (int k = 0; k < 2000; ++k) {
        const spectral::ShadingInput<float> in = point_below(rng);
        // The cone at the positions the tier sees: the point and the light in Q16.16.
        const fx::ShadingInput q = fx::to_fixed(in);
        const auto q16 = [](double v) { return fx::from_fixed(fx::to_fixed(v, 16), 16); };
        const double t = cone_t(fx::from_fixed(q.position.x, 16), fx::from_fixed(q.position.y, 16),
                                fx::from_fixed(q.position.z, 16),
                                {q16(float(kAt.x)), q16(float(kAt.y)), q16(float(kAt.z))});
        const double f = factor_of(t);
        const Zone z = zone_of(t);
        const fx::Rgb24 p = point.shade(0, q), s = spot.shade(0, q);
        const int32_t pc[3] = {p.r, p.g, p.b}, sc[3] = {s.r, s.g, s.b};
        for (int c = 0; c < 3; ++c) {
          if (z == Zone::kInside) {
            ASSERT_EQ(sc[c], pc[c]) << name << " inside the inner cone";
          } else if (z == Zone::kOutside) {
            ASSERT_EQ(sc[c], 0) << name << " past the outer cone";
          } else {
            // The factor's own rounding (Q2.30) and the cone constants' (Q12.20): 1e-5 of the
            // point light's value; and the kernels round each term's product on its own
            // attenuation, the diffuse, specular and table lerp each by a few Q8.24 steps
            // (6e-8 each): 16 of them.
            ASSERT_NEAR(sc[c], pc[c] * f, 1e-5 * std::abs(pc[c]) + 16) << name << " factor " << f;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace spectrast::test
