// Shared plumbing of the spectral tests: the CIE library loaded once, materials and lights built
// from it, and CIEDE2000 through lcms2.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "platform/color_difference.h"
#include "platform/spectral_data.h"
#include "spectral/bake.h"
#include "spectral/fixed/fast_vector.h"
#include "spectral/kernels.h"

namespace spectrast::test {

inline const platform::SpectralLibrary& library() {
  static std::unique_ptr<platform::SpectralLibrary> lib = [] {
    std::string error;
    auto l = platform::SpectralLibrary::load(platform::kDefaultColordDir,
                                             platform::default_metals_dir(), &error);
    if (!l) ADD_FAILURE() << error;
    return l;
  }();
  return *lib;
}

inline spectral::Spectrum named(const std::string& name) {
  const platform::TabulatedSpectrum* s = library().find(name);
  EXPECT_NE(s, nullptr) << name;
  return spectral::Spectrum::table(s->view());
}

inline spectral::Specular conductor(const std::string& metal) {
  const platform::MetalConstants* m = library().metal(metal);
  EXPECT_NE(m, nullptr) << metal;
  return {spectral::SpecularKind::kConductor, spectral::Spectrum::table(m->n.view()),
          spectral::Spectrum::table(m->k.view())};
}

using platform::delta_e2000;

// The lights the fixed-point kernels are compared under: a directional D65 sun and a point light
// of illuminant A (irradiance 4 at distance 1).
inline std::vector<spectral::Light> sun_and_bulb() {
  spectral::Light sun;
  sun.direction = {-0.3, -0.5, -1};
  sun.spectrum = named("CIE-D65");
  spectral::Light bulb;
  bulb.type = spectral::LightType::kPoint;
  bulb.position = {1, 2, 2};
  bulb.spectrum = named("CIE-A");
  bulb.irradiance = 4;
  return {sun, bulb};
}

// Two directional suns: sun_and_bulb's and one from another side (the directional-only kernels'
// tests: more than one light, none of them a point).
inline std::vector<spectral::Light> two_suns() {
  spectral::Light second = sun_and_bulb().front();
  second.direction = {0.6f, -0.2f, -0.8f};
  return {sun_and_bulb().front(), second};
}

// One material per model: Lambert TCS07; Phong, Schlick k_s 0.04, n = 60; Blinn gold, n = 300.
struct NamedMaterial {
  const char* name;
  spectral::Material material;
};
inline std::vector<NamedMaterial> one_material_per_model() {
  spectral::Material lambert;
  lambert.kd = named("CIE-TCS07");
  spectral::Material phong = lambert;
  phong.model = spectral::Model::kPhong;
  phong.ks = {spectral::SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
  phong.shininess = 60;
  spectral::Material gold;
  gold.model = spectral::Model::kBlinn;
  gold.ks = conductor("Au");
  gold.shininess = 300;
  return {{"lambert", lambert}, {"phong", phong}, {"blinn gold", gold}};
}

// A random shading point on a patch in z = 0 with a tilted normal, seen from z = 4.
inline spectral::ShadingInput<float> random_input(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  const float px = 0.5f * u(rng), py = 0.5f * u(rng);
  const float nx = u(rng), ny = u(rng), nz = 1.2f + u(rng);
  const float ex = 3 * u(rng), ey = 3 * u(rng);
  return {{px, py, 0}, {nx, ny, nz}, {ex, ey, 4}};
}

// Everything one mode needs for a scene of one material and some lights.
template <class T>
struct PreparedScene {
  spectral::SpectralSamples samples;
  spectral::PreparedSamples<T> weights;
  spectral::PreparedLights<T> lights;
  spectral::PreparedMaterial<T> material;
};

// Reference (native grid) when bands == 0, else `bands` bands over 360-830 nm; lines of every
// light are added as explicit samples in both.
template <class T>
std::unique_ptr<PreparedScene<T>> prepare(const spectral::Material& m,
                                          const std::vector<spectral::Light>& lights,
                                          uint32_t bands) {
  const spectral::Observer& o = library().observer();
  auto s = std::make_unique<PreparedScene<T>>();
  s->samples = bands == 0 ? spectral::SpectralSamples::native_grid(o)
                          : spectral::SpectralSamples::bands(o, bands, 360, 830);
  for (const auto& l : lights) s->samples.add_lines_of(o, l.spectrum);
  spectral::prepare_samples(s->samples, &s->weights);
  s->lights.count = uint32_t(lights.size());
  for (size_t i = 0; i < lights.size(); ++i) {
    spectral::prepare_light(o, s->samples, lights[i], &s->lights.light[i]);
  }
  spectral::prepare_material(s->samples, m, &s->material);
  return s;
}

template <class T>
spectral::Xyz shade(const PreparedScene<T>& s, spectral::V3<T> n, spectral::V3<T> eye) {
  const spectral::ShadingInput<T> in{{0, 0, 0}, n, eye};
  return spectral::shade_spectral_general(in, s.material, s.lights, s.weights);
}

// A kernel's variant (`variant(in)`) against the general kernel (`general(in)`) on 5,000 random
// inputs (random_input): the same colour bit for bit, and enough of them lit (green > 0) that
// the comparison is not of black pixels.
template <class General, class Variant>
void expect_same_bits(uint32_t seed, General general, Variant variant) {
  std::mt19937 rng(seed);
  int lit = 0;
  for (int k = 0; k < 5000; ++k) {
    const spectral::ShadingInput<float> in = random_input(rng);
    const auto a = general(in), b = variant(in);
    ASSERT_EQ(b.r, a.r);
    ASSERT_EQ(b.g, a.g);
    ASSERT_EQ(b.b, a.b);
    lit += a.g > 0;
  }
  EXPECT_GT(lit, 1000);
}

// The worst error, in Q2.30 steps, of a fixed-point normalisation (`normalize(Vec3i&)`, false for
// zero) against long double, over 50,000 random vectors with components of 1 to 31 bits; every
// component is asserted within `bound` steps, the zero vector refused, and the corner of the
// input range, (-2^31, -2^31, 2^31 - 1), within `bound` of its unit vector.
template <class Normalize>
long double worst_normalize_steps(Normalize normalize, uint64_t seed, long double bound) {
  spectral::fixed::Vec3i zero{0, 0, 0};
  EXPECT_FALSE(normalize(zero));
  spectral::fixed::Vec3i corner{INT32_MIN, INT32_MIN, INT32_MAX};
  EXPECT_TRUE(normalize(corner));
  EXPECT_NEAR(corner.x, -1073741824.0 / std::sqrt(3.0), double(bound));
  long double worst = 0;
  const auto check = [&](spectral::fixed::Vec3i v, const char* what) {
    const long double x = v.x, y = v.y, z = v.z, len = std::sqrt(x * x + y * y + z * z);
    EXPECT_TRUE(normalize(v)) << what;
    for (const auto& [got, want] : {std::pair{v.x, x}, std::pair{v.y, y}, std::pair{v.z, z}}) {
      const long double err = std::fabs(got - want / len * 1073741824.0L);
      worst = std::max(worst, err);
      EXPECT_LE(err, bound) << what;
    }
  };
  // Negative powers of two as the largest component (their one's-complement magnitude is a bit
  // shorter than their magnitude), and components of only 0 and -1.
  for (int k = 0; k < 31; ++k) {
    const int32_t p = int32_t(uint32_t{1} << k);
    check({-p, 0, 0}, "-2^k");
    check({-p, p - 1, 0}, "-2^k with 2^k - 1");
    check({-p, -p, -p}, "-2^k thrice");
  }
  check({INT32_MIN, 0, 0}, "-2^31");
  check({0, -1, 0}, "-1");
  check({-1, -1, -1}, "-1 thrice");
  check({-1, 1, 0}, "-1 and 1");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 50000; ++i) {
    const int bits = 1 + int(rng() % 31);
    const auto component = [&] {
      const int32_t m = int32_t(rng() % (uint64_t{1} << bits));
      return (rng() & 1) ? -m : m;
    };
    spectral::fixed::Vec3i v{component(), component(), component()};
    if (v.x == 0 && v.y == 0 && v.z == 0) continue;
    const long double x = v.x, y = v.y, z = v.z, len = std::sqrt(x * x + y * y + z * z);
    EXPECT_TRUE(normalize(v));
    for (const auto& [got, want] : {std::pair{v.x, x}, std::pair{v.y, y}, std::pair{v.z, z}}) {
      const long double err = std::fabs(got - want / len * 1073741824.0L);
      worst = std::max(worst, err);
      EXPECT_LE(err, bound) << "component of " << bits << " bits";
      if (err > bound) return worst;
    }
  }
  return worst;
}

}  // namespace spectrast::test
