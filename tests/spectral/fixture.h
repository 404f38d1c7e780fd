// Shared plumbing of the spectral tests: the CIE library loaded once, materials and lights built
// from it, and CIEDE2000 through lcms2.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "platform/color_difference.h"
#include "platform/spectral_data.h"
#include "spectral/bake.h"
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

}  // namespace spectrast::test
