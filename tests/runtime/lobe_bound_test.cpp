// runtime/lobe_bound.h against the microcontroller tier's own lobe: for random meshlets (points
// in a sphere, packed normals in a cone), eyes and lights, wherever lobe_is_dark says the lobe is
// 0, the kernels' Blinn or Phong term (model_terms with McuOps) is 0 at every point shaded from
// the meshlet's vertices; and it says so often enough to matter, and never without a bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "runtime/lobe_bound.h"
#include "spectral/fixed/mcu_kernels.h"
#include "spectral/fixed/power_table.h"

namespace {

using namespace spectrast;
namespace fx = spectral::fixed;

struct Vec {
  double x, y, z;
};
Vec operator+(Vec a, Vec b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec operator*(double s, Vec a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(Vec a, Vec b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec unit(Vec a) {
  return (1.0 / std::sqrt(dot(a, a))) * a;
}

Vec random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return unit({g(rng), g(rng), g(rng)});
}

// A direction within `spread` radians of `axis`.
Vec in_cone(std::mt19937_64& rng, Vec axis, double spread) {
  std::uniform_real_distribution<double> u(0, 1);
  const Vec helper = std::fabs(axis.x) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
  const Vec a = unit(helper + (-dot(helper, axis)) * axis);
  const Vec b = {axis.y * a.z - axis.z * a.y, axis.z * a.x - axis.x * a.z,
                 axis.x * a.y - axis.y * a.x};
  const double t = spread * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
  return std::cos(t) * axis + std::sin(t) * (std::cos(phi) * a + std::sin(phi) * b);
}

fx::Vec3i q(Vec v, double scale) {
  return {int32_t(std::lround(v.x * scale)), int32_t(std::lround(v.y * scale)),
          int32_t(std::lround(v.z * scale))};
}

struct Case {
  runtime::LobeView view;
  runtime::MeshletRecord meshlet{};
  Vec centre{};
  double radius = 0;
  Vec positions[8]{}, normals[8]{};  // the meshlet's vertices; normals as packed (int16 scale)
  fx::PowerTable power;
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Case c{};
  c.view.model = u(rng) < 0.7 ? spectral::Model::kBlinn : spectral::Model::kPhong;
  fx::make_power_table(uint32_t((4 + u(rng) * 1020) * 256), &c.power);
  c.view.theta_lo = std::acos(float(c.power.lo) * 0x1p-30f);
  c.centre = {4 * u(rng) - 2, 4 * u(rng) - 2, 4 * u(rng) - 2};
  c.radius = 0.02 + 0.3 * u(rng);
  const Vec axis = random_unit(rng);
  const double spread = 0.6 * u(rng);
  double widest = 0;
  for (int k = 0; k < 8; ++k) {
    c.positions[k] = c.centre + (c.radius * std::cbrt(u(rng))) * random_unit(rng);
    const fx::Vec3i n = q(in_cone(rng, axis, spread), 32767.0);
    c.normals[k] = {double(n.x), double(n.y), double(n.z)};
    widest = std::max(widest, std::acos(std::min(1.0, dot(unit(c.normals[k]), axis))));
  }
  for (int k = 0; k < 3; ++k)
    c.meshlet.normal_axis[k] = float(k == 0 ? axis.x : k == 1 ? axis.y : axis.z);
  c.meshlet.normal_spread = float(widest + 1e-6);
  const Vec eye = c.centre + (c.radius * (1.2 + 20 * u(rng))) * random_unit(rng);
  c.view.eye[0] = float(eye.x), c.view.eye[1] = float(eye.y), c.view.eye[2] = float(eye.z);
  c.view.light_count = 1 + uint32_t(rng() % 2);
  const Vec v0 = unit(eye + (-1.0) * c.centre);
  for (uint32_t l = 0; l < c.view.light_count; ++l) {
    const bool point = u(rng) < 0.3;
    // Half the lights near the edge of the highlight: the mirror of the view about a normal
    // turned from the cone's axis by about the lobe's reach and the cone's spread.
    Vec d = random_unit(rng);
    if (u(rng) < 0.5) {
      const Vec m = in_cone(rng, axis, c.view.theta_lo + spread + 0.3);
      d = unit(2 * dot(m, v0) * m + (-1.0) * v0);
    }
    const Vec v = point ? c.centre + (c.radius * (1.5 + 20 * u(rng))) * d : d;
    c.view.light[l] = {point, {float(v.x), float(v.y), float(v.z)}};
  }
  return c;
}

// The kernels' lobe for light l at the point with weights w over vertices k[0..2]: the shading
// inputs in their fixed-point formats (positions Q16.16, unit vectors Q2.30), as the firmware's.
int32_t lobe_at(const Case& c, uint32_t l, const int k[3], const double w[3]) {
  Vec p{0, 0, 0}, n{0, 0, 0};
  for (int j = 0; j < 3; ++j) p = p + w[j] * c.positions[k[j]], n = n + w[j] * c.normals[k[j]];
  fx::Vec3i ni = q(n, 1.0),
            v = q({c.view.eye[0] - p.x, c.view.eye[1] - p.y, c.view.eye[2] - p.z}, 65536.0);
  const runtime::LobeView::Light& light = c.view.light[l];
  fx::Vec3i li = light.point ? q({light.v[0] - p.x, light.v[1] - p.y, light.v[2] - p.z}, 65536.0)
                             : q({light.v[0], light.v[1], light.v[2]}, 1073741824.0);
  if (!fx::normalize_mcu(ni) || !fx::normalize_mcu(v) || !fx::normalize_mcu(li)) return 0;
  const fx::FixedTerms t =
      c.view.model == spectral::Model::kBlinn
          ? fx::model_terms<spectral::Model::kBlinn, fx::McuOps>(ni, li, v, c.power)
          : fx::model_terms<spectral::Model::kPhong, fx::McuOps>(ni, li, v, c.power);
  return t.specular;
}

TEST(LobeBound, WhereItSaysDarkTheKernelsLobeIsZero) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  int dark = 0, lit_somewhere = 0;
  for (int i = 0; i < 20000; ++i) {
    const Case c = random_case(rng);
    const float centre[3] = {float(c.centre.x), float(c.centre.y), float(c.centre.z)};
    const bool said = runtime::lobe_is_dark(c.view, centre, float(c.radius), c.meshlet);
    dark += said;
    bool lit = false;
    for (int s = 0; s < 64; ++s) {
      const int k[3] = {int(rng() % 8), int(rng() % 8), int(rng() % 8)};
      double w[3] = {u(rng), u(rng), u(rng)};
      const double sum = w[0] + w[1] + w[2];
      for (double& x : w) x /= sum;
      for (uint32_t l = 0; l < c.view.light_count; ++l) {
        const int32_t lobe = lobe_at(c, l, k, w);
        lit = lit || lobe > 0;
        if (said) {
          ASSERT_EQ(lobe, 0) << "case " << i << ", light " << l;
        }
      }
    }
    lit_somewhere += lit;
  }
  // Not vacuous: both answers common, and the lobe lit in many of the cases not said dark.
  EXPECT_GT(dark, 4000);
  EXPECT_LT(dark, 16000);
  EXPECT_GT(lit_somewhere, 2000);
  std::printf("lobe_is_dark: %d of 20000 meshlets dark; %d lit at a sampled point\n", dark,
              lit_somewhere);
}

TEST(LobeBound, NothingIsBoundedWithoutABound) {
  std::mt19937_64 rng(7);
  Case c = random_case(rng);
  c.view.model = spectral::Model::kBlinn;
  // A light behind the meshlet, far from its normals: dark.
  const float axis[3] = {0, 0, 1};
  for (int k = 0; k < 3; ++k) c.meshlet.normal_axis[k] = axis[k];
  c.meshlet.normal_spread = 0.1f;
  const float centre[3] = {0, 0, 0};
  c.view.eye[0] = 0, c.view.eye[1] = 0, c.view.eye[2] = 5;
  c.view.light_count = 1;
  c.view.light[0] = {false, {0, 0, -1}};
  ASSERT_TRUE(runtime::lobe_is_dark(c.view, centre, 0.1f, c.meshlet));
  Case eye_inside = c;  // the eye within the sphere: V could be anything
  eye_inside.view.eye[2] = 0.05f;
  EXPECT_FALSE(runtime::lobe_is_dark(eye_inside.view, centre, 0.1f, eye_inside.meshlet));
  Case wide = c;  // normals that bound nothing
  wide.meshlet.normal_spread = runtime::kHalfPi;
  EXPECT_FALSE(runtime::lobe_is_dark(wide.view, centre, 0.1f, wide.meshlet));
  Case lambert = c;  // no lobe to bound: its kernel is already the lobe-free one
  lambert.view.model = spectral::Model::kLambert;
  EXPECT_FALSE(runtime::lobe_is_dark(lambert.view, centre, 0.1f, lambert.meshlet));
  Case facing = c;  // the light at the mirror direction: lit
  facing.view.light[0] = {false, {0, 0, 1}};
  EXPECT_FALSE(runtime::lobe_is_dark(facing.view, centre, 0.1f, facing.meshlet));
}

}  // namespace
