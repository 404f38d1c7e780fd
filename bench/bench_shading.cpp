// Per-sample cost of the shading kernels: lambert, phong, blinn in reference, sampled:4/16/64 and
// baked, float and fixed; the frame plan's gain (Blinn with k_s = 0 specialised to Lambert vs
// --no-specialize); and baked's independence from spectral resolution.
//   ./build/bench/bench_shading          (items_per_second = shaded samples per second)
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "platform/spectral_data.h"
#include "spectral/color_space.h"
#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/prepare.h"
#include "spectral/frame_plan.h"

namespace {

using namespace spectrast;
using spectral::Model;

const platform::SpectralLibrary& library() {
  static std::unique_ptr<platform::SpectralLibrary> lib = [] {
    std::string error;
    auto l = platform::SpectralLibrary::load(platform::kDefaultColordDir,
                                             platform::default_metals_dir(), &error);
    if (!l) {
      std::fprintf(stderr, "bench_shading: %s\n", error.c_str());
      std::exit(1);
    }
    return l;
  }();
  return *lib;
}

spectral::Spectrum named(const char* name) {
  return spectral::Spectrum::table(library().find(name)->view());
}

spectral::Material material(Model model, bool zero_ks = false) {
  spectral::Material m;
  m.model = model;
  m.kd = named("CIE-TCS07");
  if (model != Model::kLambert) {
    m.ks = {spectral::SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
    if (zero_ks) m.ks = {spectral::SpecularKind::kConstant, spectral::Spectrum::constant(0), {}};
    m.shininess = 60;
  }
  return m;
}

std::vector<spectral::Light> lights() {
  spectral::Light sun;
  sun.direction = {-0.3, -0.5, -1};
  sun.spectrum = named("CIE-D65");
  return {sun};
}

const std::vector<spectral::ShadingInput<float>>& inputs() {
  static std::vector<spectral::ShadingInput<float>> v = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<spectral::ShadingInput<float>> out(4096);
    for (auto& in : out)
      in = {{0.5f * u(rng), 0.5f * u(rng), 0}, {u(rng), u(rng), 1.5f + u(rng)}, {0, 0, 4}};
    return out;
  }();
  return v;
}

void run_plan(benchmark::State& state, const spectral::Material& m, spectral::ModeSpec mode,
              bool specialize) {
  const auto ls = lights();
  auto plan = std::make_unique<spectral::FramePlan>();
  plan->build(library().observer(), &m, 1, ls.data(), uint32_t(ls.size()), mode, specialize);
  const auto& in = inputs();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan->shade(0, in[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Float(benchmark::State& state, Model model, spectral::Mode mode, uint32_t bands) {
  run_plan(state, material(model), {mode, bands}, true);
}

#define FLOAT_KERNELS(NAME, MODEL)                                                     \
  BENCHMARK_CAPTURE(BM_Float, NAME##_reference, MODEL, spectral::Mode::kReference, 0); \
  BENCHMARK_CAPTURE(BM_Float, NAME##_sampled4, MODEL, spectral::Mode::kSampled, 4);    \
  BENCHMARK_CAPTURE(BM_Float, NAME##_sampled16, MODEL, spectral::Mode::kSampled, 16);  \
  BENCHMARK_CAPTURE(BM_Float, NAME##_sampled64, MODEL, spectral::Mode::kSampled, 64);  \
  BENCHMARK_CAPTURE(BM_Float, NAME##_baked, MODEL, spectral::Mode::kBaked, 0)
FLOAT_KERNELS(lambert, Model::kLambert);
FLOAT_KERNELS(phong, Model::kPhong);
FLOAT_KERNELS(blinn, Model::kBlinn);

// The frame plan pays: Blinn with k_s = 0 runs the Lambert kernel unless --no-specialize.
void BM_PlanGain(benchmark::State& state, spectral::Mode mode, bool specialize) {
  run_plan(state, material(Model::kBlinn, true), {mode, 16}, specialize);
}
BENCHMARK_CAPTURE(BM_PlanGain, blinn_ks0_sampled16_specialized, spectral::Mode::kSampled, true);
BENCHMARK_CAPTURE(BM_PlanGain, blinn_ks0_sampled16_no_specialize, spectral::Mode::kSampled, false);
BENCHMARK_CAPTURE(BM_PlanGain, blinn_ks0_baked_specialized, spectral::Mode::kBaked, true);
BENCHMARK_CAPTURE(BM_PlanGain, blinn_ks0_baked_no_specialize, spectral::Mode::kBaked, false);

// Baked under a 95-sample daylight and under two laser lines: the same per-sample work.
void BM_BakedResolution(benchmark::State& state, bool lasers) {
  std::vector<spectral::Light> ls = lights();
  static const spectral::Line lines[] = {{532, 1}, {638, 0.5}};
  if (lasers) ls[0].spectrum = spectral::Spectrum::lines({lines, 2});
  const spectral::Material m = material(Model::kBlinn);
  auto plan = std::make_unique<spectral::FramePlan>();
  plan->build(library().observer(), &m, 1, ls.data(), 1, {spectral::Mode::kBaked, 0}, true);
  state.counters["samples"] = plan->sample_count();
  const auto& in = inputs();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(plan->shade(0, in[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_BakedResolution, daylight_95_samples, false);
BENCHMARK_CAPTURE(BM_BakedResolution, two_laser_lines, true);

// Fixed point: the double-precision preparation its tables come from, on the given samples.
struct Prepared {
  std::unique_ptr<spectral::PreparedSamples<double>> weights =
      std::make_unique<spectral::PreparedSamples<double>>();
  std::unique_ptr<spectral::PreparedLights<double>> lights =
      std::make_unique<spectral::PreparedLights<double>>();
  std::unique_ptr<spectral::PreparedMaterial<double>> material =
      std::make_unique<spectral::PreparedMaterial<double>>();
  spectral::fixed::Lights fixed_lights{};
  std::vector<spectral::fixed::ShadingInput> inputs;
};

Prepared prepare(const spectral::SpectralSamples& s, Model model) {
  Prepared p;
  const auto ls = lights();
  spectral::prepare_samples(s, p.weights.get());
  p.lights->count = 1;
  spectral::prepare_light(library().observer(), s, ls[0], &p.lights->light[0]);
  spectral::prepare_material(s, material(model), p.material.get());
  spectral::fixed::prepare_lights(*p.lights, &p.fixed_lights);
  for (const auto& f : inputs()) p.inputs.push_back(spectral::fixed::to_fixed(f));
  return p;
}

// Both fixed-point tiers on the same tables: kFast picks spectral/fixed/fast_kernels.h.
template <Model kModel, spectral::BakedSpecular kSpec, bool kFast>
void BM_FixedBaked(benchmark::State& state) {
  const Prepared p = prepare(spectral::SpectralSamples::native_grid(library().observer()), kModel);
  auto baked = std::make_unique<spectral::BakedMaterial>();
  spectral::bake_material(*p.material, *p.lights, *p.weights, baked.get());
  auto x = std::make_unique<spectral::fixed::BakedMaterial>();
  spectral::fixed::prepare_baked(*baked, spectral::rgb_from_xyz(spectral::kSrgb), 1, x.get());
  auto power = std::make_unique<spectral::fixed::PowerTable>();
  if constexpr (kFast) spectral::fixed::make_power_table(x->shininess_q8, power.get());
  const auto& in = p.inputs;
  const spectral::fixed::Lights& lx = p.fixed_lights;
  size_t i = 0;
  for (auto _ : state) {
    const spectral::fixed::ShadingInput& point = in[i++ & 4095];
    if constexpr (kFast) {
      benchmark::DoNotOptimize(
          spectral::fixed::shade_baked_fast<kModel, kSpec, true>(point, *x, *power, lx));
    } else {
      benchmark::DoNotOptimize(spectral::fixed::shade_baked<kModel, kSpec, true>(point, *x, lx));
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FixedBaked<Model::kLambert, spectral::BakedSpecular::kNone, false>)
    ->Name("BM_Fixed/lambert_baked");
BENCHMARK(BM_FixedBaked<Model::kPhong, spectral::BakedSpecular::kTable, false>)
    ->Name("BM_Fixed/phong_baked");
BENCHMARK(BM_FixedBaked<Model::kBlinn, spectral::BakedSpecular::kTable, false>)
    ->Name("BM_Fixed/blinn_baked");
BENCHMARK(BM_FixedBaked<Model::kLambert, spectral::BakedSpecular::kNone, true>)
    ->Name("BM_FixedFast/lambert_baked");
BENCHMARK(BM_FixedBaked<Model::kPhong, spectral::BakedSpecular::kTable, true>)
    ->Name("BM_FixedFast/phong_baked");
BENCHMARK(BM_FixedBaked<Model::kBlinn, spectral::BakedSpecular::kTable, true>)
    ->Name("BM_FixedFast/blinn_baked");

template <Model kModel, spectral::SpecularKind kSpec>
void BM_FixedSampled(benchmark::State& state) {
  const spectral::SpectralSamples s =
      spectral::SpectralSamples::bands(library().observer(), uint32_t(state.range(0)), 360, 830);
  const Prepared p = prepare(s, kModel);
  auto xm = std::make_unique<spectral::fixed::SampledMaterial>();
  spectral::fixed::prepare_sampled(*p.material, xm.get(), s.count());
  auto xw = std::make_unique<spectral::fixed::SampledLights>();
  spectral::fixed::prepare_sampled_lights(*p.lights, *p.weights,
                                          spectral::rgb_from_xyz(spectral::kSrgb), 1, xw.get());
  const auto& in = p.inputs;
  const spectral::fixed::Lights& lx = p.fixed_lights;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        spectral::fixed::shade_sampled<kModel, kSpec, true>(in[i++ & 4095], *xm, *xw, lx));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FixedSampled<Model::kLambert, spectral::SpecularKind::kNone>)
    ->Name("BM_Fixed/lambert_sampled")
    ->Arg(4)
    ->Arg(16)
    ->Arg(64);
BENCHMARK(BM_FixedSampled<Model::kPhong, spectral::SpecularKind::kSchlick>)
    ->Name("BM_Fixed/phong_sampled")
    ->Arg(4)
    ->Arg(16)
    ->Arg(64);
BENCHMARK(BM_FixedSampled<Model::kBlinn, spectral::SpecularKind::kSchlick>)
    ->Name("BM_Fixed/blinn_sampled")
    ->Arg(4)
    ->Arg(16)
    ->Arg(64);

}  // namespace

BENCHMARK_MAIN();
