#include "verify/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <type_traits>
#include <vector>

#include "platform/thread_pool.h"
#include "raster/rasterizer.h"
#include "raster/tile_renderer.h"
#include "spectral/fixed/fixed_plan.h"
#include "spectral/frame_plan.h"
#include "spectral/fresnel.h"
#include "verify/stability_cases.h"

namespace spectrast::verify {
namespace stability_support {

Plans plans(const platform::SpectralLibrary& lib, const Material& m, const Light& l) {
  Plans p;
  auto make = [&](ModeSpec mode) {
    auto plan = std::make_unique<spectral::FramePlan>();
    plan->build(lib.observer(), &m, 1, &l, 1, mode, true);
    return plan;
  };
  p.reference = make({Mode::kReference, 0});
  p.sampled = make({Mode::kSampled, 16});
  p.baked = make({Mode::kBaked, 0});
  p.to_rgb = spectral::rgb_from_xyz(spectral::kSrgb);
  p.to_xyz = p.to_rgb.inverse();
  p.fixed = std::make_unique<fx::FixedPlan>();
  p.fixed->build(*p.baked, p.to_rgb, 1.0, true);
  p.fast = std::make_unique<fx::FixedPlan>();
  p.fast->build(*p.baked, p.to_rgb, 1.0, true, fx::FixedTier::kFast);
  p.mcu = std::make_unique<fx::FixedPlan>();
  p.mcu->build(*p.baked, p.to_rgb, 1.0, true, fx::FixedTier::kMcu);
  return p;
}

spectral::ShadingInput<float> input(spectral::V3<double> n, spectral::V3<double> eye) {
  return {
      {0, 0, 0}, {float(n.x), float(n.y), float(n.z)}, {float(eye.x), float(eye.y), float(eye.z)}};
}

const fx::FixedPlan& tier_plan(const Plans& p, fx::FixedTier tier) {
  return tier == fx::FixedTier::kFast ? *p.fast : (tier == fx::FixedTier::kMcu ? *p.mcu : *p.fixed);
}

double fixed_y(const Plans& p, const spectral::ShadingInput<float>& in, fx::FixedTier tier) {
  const fx::Rgb24 c = tier_plan(p, tier).shade(0, fx::to_fixed(in));
  return (p.to_xyz *
          spectral::Xyz{fx::from_fixed(c.r, 24), fx::from_fixed(c.g, 24), fx::from_fixed(c.b, 24)})
      .y;
}

StabilityCase make(std::string name, std::string measure, double worst, double tolerance) {
  return {std::move(name), std::move(measure), worst, tolerance,
          std::isfinite(worst) && worst <= tolerance};
}

Light light_of(const platform::SpectralLibrary& lib, const char* name, spectral::Vec3 dir,
               double e) {
  Light l;
  l.direction = dir;
  l.spectrum = spectral::Spectrum::table(lib.find(name)->view());
  l.irradiance = e;
  return l;
}

}  // namespace stability_support

namespace {

using namespace stability_support;

// --- Angular terms -------------------------------------------------------------------------

void shininess(std::vector<StabilityCase>& out) {
  // Fixed point against long double over the whole range; float is monotone and finite.
  double worst_steps = 0, violations = 0;
  for (double n : {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
    for (int e = -60; e <= 0; ++e) {
      const uint64_t d = uint64_t(std::ldexp(1.0L, e) * 4611686018427387904.0L);
      const long double want =
          std::exp((long double)n * std::log1p(-(long double)d / 4611686018427387904.0L)) *
          1073741824.0L;
      worst_steps = std::max<double>(
          worst_steps, std::fabs((long double)fx::pow_q30(d, fx::shininess_q8(n)) - want));
    }
  }
  const spectral::V3<float> nrm{0, 0, 1}, l{0.3f / 1.0440307f, 0, 1 / 1.0440307f};
  for (double off = 1e-4; off < 0.5; off *= 1.7) {
    spectral::V3<float> v{-0.3f + float(off), 0, 1};
    spectral::normalize(v);
    double previous = 2;
    for (double n = 1; n <= 1e6; n *= 1.5) {
      const double s = spectral::light_terms<Model::kBlinn>(nrm, l, v, n).specular;
      if (!std::isfinite(s) || s > previous || s < 0) ++violations;
      previous = s;
    }
  }
  out.push_back(
      make("shininess 1..1e6, fixed cos^n", "Q2.30 steps from long double", worst_steps, 4));
  out.push_back(make("shininess 1..1e6, float: finite and monotone", "violations", violations, 0));
}

void mirror_peak(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material m;
  m.model = Model::kBlinn;
  m.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0.5), {}};
  m.shininess = 1e6;
  Material white;
  white.kd = spectral::Spectrum::constant(1);
  const Light l = light_of(lib, "CIE-D65", {0, 0, -1});
  const Plans p = plans(lib, m, l), w = plans(lib, white, l);
  const auto in = input({0, 0, 1}, {0, 0, 5});  // N.H = 1 exactly
  const double ref = p.reference->shade(0, in).y / w.reference->shade(0, in).y;
  const double sam = p.sampled->shade(0, in).y / w.sampled->shade(0, in).y;
  const double fix = fixed_y(p, in) / fixed_y(w, in);
  const double fast = fixed_y(p, in, fx::FixedTier::kFast) / fixed_y(w, in, fx::FixedTier::kFast);
  // Past kMcuMaxShininessQ8 the microcontroller tier takes the fast kernel: the same peak.
  const double mcu = fixed_y(p, in, fx::FixedTier::kMcu) / fixed_y(w, in, fx::FixedTier::kMcu);
  out.push_back(make("N.H = 1, n = 1e6: peak is k_s (reference)", "|Y/Y_white - k_s|",
                     std::fabs(ref - 0.5), 1e-12));
  out.push_back(make("N.H = 1, n = 1e6: peak is k_s (sampled:16 float)", "|Y/Y_white - k_s|",
                     std::fabs(sam - 0.5), 1e-6));
  out.push_back(make("N.H = 1, n = 1e6: peak is k_s (baked fixed)", "|Y/Y_white - k_s|",
                     std::fabs(fix - 0.5), 1e-6));
  out.push_back(make("N.H = 1, n = 1e6: peak is k_s (baked fast tier: fixed-mcu past n = 1024)",
                     "|Y/Y_white - k_s|", std::fabs(fast - 0.5), 1e-6));
  out.push_back(make("N.H = 1, n = 1e6: peak is k_s (baked fixed-mcu)", "|Y/Y_white - k_s|",
                     std::fabs(mcu - 0.5), 1e-6));
}

void grazing(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material m;
  m.model = Model::kBlinn;
  m.kd = spectral::Spectrum::table(lib.find("CIE-TCS05")->view());
  m.ks = {SpecularKind::kSchlick, spectral::Spectrum::constant(0.04), {}};
  m.shininess = 50;
  double worst_float = 0, worst_fixed = 0, worst_fast = 0, worst_mcu = 0;
  for (double c : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    const double s = std::sqrt(1 - c * c);
    const Light l = light_of(lib, "CIE-D65", {-s, 0, -c});  // light at grazing incidence
    const Plans p = plans(lib, m, l);
    for (const spectral::V3<double> eye :
         {spectral::V3<double>{-s * 5, 0, c * 5}, spectral::V3<double>{s * 5, 0, c * 5},
          spectral::V3<double>{0, 0, 5}}) {
      const auto in = input({0, 0, 1}, eye);
      const double ref = p.reference->shade(0, in).y;
      // Relative to the head-on scale (irradiance 1): the error a viewer could see.
      worst_float = std::max(worst_float, std::fabs(p.baked->shade(0, in).y - ref));
      worst_fixed = std::max(worst_fixed, std::fabs(fixed_y(p, in) - ref));
      worst_fast = std::max(worst_fast, std::fabs(fixed_y(p, in, fx::FixedTier::kFast) - ref));
      worst_mcu = std::max(worst_mcu, std::fabs(fixed_y(p, in, fx::FixedTier::kMcu) - ref));
      if (!std::isfinite(p.sampled->shade(0, in).y)) worst_float = INFINITY;
    }
  }
  // Stated tolerance 1e-3 of the head-on value (about 0.01 CIEDE2000): at the grazing mirror
  // direction L and V cancel in x, and the float half vector keeps only ~1e-4 of its direction.
  out.push_back(make("grazing light and view, N.L and N.V 1e-7..1e-2 (baked float)",
                     "|Y - Y_ref| / E", worst_float, 1e-3));
  out.push_back(make("grazing light and view, N.L and N.V 1e-7..1e-2 (baked fixed)",
                     "|Y - Y_ref| / E", worst_fixed, 1e-3));
  out.push_back(make(
      "grazing light and view, N.L and N.V 1e-7..1e-2 (baked fast tier: fixed-mcu past n = 1024)",
      "|Y - Y_ref| / E", worst_fast, 1e-3));
  out.push_back(make("grazing light and view, N.L and N.V 1e-7..1e-2 (baked fixed-mcu)",
                     "|Y - Y_ref| / E", worst_mcu, 1e-3));
}

void degenerate_vectors(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  Material m;
  m.model = Model::kBlinn;
  m.kd = spectral::Spectrum::constant(0.5);
  m.ks = {SpecularKind::kConstant, spectral::Spectrum::constant(0.5), {}};
  m.shininess = 20;
  const Light l = light_of(lib, "CIE-D65", {0, 0.1, -1});
  Material matte = m;
  matte.model = Model::kLambert;
  const Plans p = plans(lib, m, l), q = plans(lib, matte, l);
  double bad = 0;
  // L = -V: no half vector, so no highlight: exactly the diffuse term. A zero normal: black.
  const spectral::V3<double> to_light{0, -0.1 / 1.00499, 1 / 1.00499};
  const auto opposite = input({0, 0, 1}, {-to_light.x * 5, -to_light.y * 5, -to_light.z * 5});
  const auto zero = input({0, 0, 0}, {0, 0, 5});
  for (const spectral::FramePlan* plan : {p.reference.get(), p.sampled.get(), p.baked.get()}) {
    const spectral::Xyz c = plan->shade(0, zero);
    bad += !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || c.y != 0;
  }
  bad += !(p.reference->shade(0, opposite).y == q.reference->shade(0, opposite).y);
  bad += !(p.sampled->shade(0, opposite).y == q.sampled->shade(0, opposite).y);
  bad += !(p.baked->shade(0, opposite).y == q.baked->shade(0, opposite).y);
  for (const fx::FixedPlan* plan : {p.fixed.get(), p.fast.get(), p.mcu.get()}) {
    const fx::Rgb24 z = plan->shade(0, fx::to_fixed(zero));
    bad += z.r != 0 || z.g != 0 || z.b != 0;
  }
  bad += std::fabs(fixed_y(p, opposite) - fixed_y(q, opposite)) > 1e-6;
  for (const fx::FixedTier tier : {fx::FixedTier::kFast, fx::FixedTier::kMcu})
    bad += std::fabs(fixed_y(p, opposite, tier) - fixed_y(q, opposite, tier)) > 1e-6;
  out.push_back(make("L = -V (diffuse only) and zero-length normals (black), all modes",
                     "wrong or NaN results", bad, 0));
}

// --- Fresnel ---------------------------------------------------------------------------------

void fresnel(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  const platform::MetalConstants* al = lib.metal("Al");
  double worst = 0;
  for (size_t i = 0; i < al->n.nm.size(); ++i) {
    const double n = al->n.value[i], k = al->k.value[i];
    const double r0 = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    worst = std::max({worst, std::fabs(spectral::fresnel_conductor(1, n, k) - r0),
                      std::fabs(spectral::fresnel_conductor(0, n, k) - 1)});
  }
  out.push_back(make("Fresnel, aluminium (kappa up to 9), 0 and 90 degrees", "|R - closed form|",
                     worst, 1e-14));
  const double eta = 1 + 1e-6;
  const double r0 = (eta - 1) * (eta - 1) / ((eta + 1) * (eta + 1));
  out.push_back(make("Fresnel, dielectric eta = 1 + 1e-6, 0 and 90 degrees", "|R - closed form|",
                     std::max(std::fabs(spectral::fresnel_dielectric(1, eta) - r0),
                              std::fabs(spectral::fresnel_dielectric(0, eta) - 1)),
                     1e-20));
}

// --- Spectra ---------------------------------------------------------------------------------

// The same patch through the baked fixed-point kernel, against reference.
double patch_error_fixed(const platform::SpectralLibrary& lib, const Light& l) {
  Material m;
  m.kd = spectral::Spectrum::table(lib.find("CIE-TCS08")->view());
  const Plans p = plans(lib, m, l);
  const auto in = input({0, 0.2, 1}, {0, 0, 5});
  const double ref = p.reference->shade(0, in).y, got = fixed_y(p, in);
  return ref > 0 ? std::fabs(got - ref) / ref : (got == 0 ? 0 : INFINITY);
}

double patch_error(const platform::SpectralLibrary& lib, const Light& l, ModeSpec mode) {
  Material m;
  m.kd = spectral::Spectrum::table(lib.find("CIE-TCS08")->view());
  auto a = std::make_unique<spectral::FramePlan>(), b = std::make_unique<spectral::FramePlan>();
  a->build(lib.observer(), &m, 1, &l, 1, {Mode::kReference, 0}, true);
  b->build(lib.observer(), &m, 1, &l, 1, mode, true);
  const auto in = input({0, 0.2, 1}, {0, 0, 5});
  const double ref = a->shade(0, in).y, got = b->shade(0, in).y;
  return ref > 0 ? std::fabs(got - ref) / ref : (got == 0 ? 0 : INFINITY);
}

void spectra(const platform::SpectralLibrary& lib, std::vector<StabilityCase>& out) {
  const Light f11 = light_of(lib, "CIE-F11", {0, 0, -1});
  out.push_back(make("F11 (spiky), baked float", "relative Y error",
                     patch_error(lib, f11, {Mode::kBaked, 0}), 1e-6));
  out.push_back(
      make("F11 (spiky), baked fixed", "relative Y error", patch_error_fixed(lib, f11), 1e-5));
  double worst = 0;
  const double power = f11.spectrum.integral(360, 830);
  for (uint32_t n = 1; n <= 95; ++n) {  // band averages times widths give back the whole integral
    const spectral::SpectralSamples s =
        spectral::SpectralSamples::bands(lib.observer(), n, 360, 830);
    double sum = 0;
    for (uint32_t i = 0; i < s.count(); ++i)
      sum += s.light_value(f11.spectrum, i) * (s[i].hi - s[i].lo);
    worst = std::max(worst, std::fabs(sum - power) / power);
    if (!std::isfinite(patch_error(lib, f11, {Mode::kSampled, n}))) worst = INFINITY;
  }
  out.push_back(make("F11 (spiky), sampled:1..95: bands keep all its power", "relative power error",
                     worst, 1e-12));
  static const spectral::Line narrow[] = {{532.05, 1.0}};  // a 0.1 nm laser: a line
  static const spectral::Line on_edge[] = {{530.0, 1.0}};  // 47 bands of 10 nm: an edge at 530
  Light l;
  l.direction = {0, 0, -1};
  l.spectrum = spectral::Spectrum::lines({narrow, 1});
  worst = 0;
  for (uint32_t n : {1u, 2u, 7u, 16u, 95u})
    worst = std::max(worst, patch_error(lib, l, {Mode::kSampled, n}));
  out.push_back(make("0.1 nm laser line, sampled:1..95", "relative Y error", worst, 1e-5));
  out.push_back(
      make("0.1 nm laser line, baked fixed", "relative Y error", patch_error_fixed(lib, l), 1e-5));
  l.spectrum = spectral::Spectrum::lines({on_edge, 1});
  out.push_back(make("line exactly on a band edge (530 nm, 47 bands)", "relative Y error",
                     patch_error(lib, l, {Mode::kSampled, 47}), 1e-5));
  for (double k : {1000.0, 20000.0}) {
    Light b;
    b.direction = {0, 0, -1};
    b.spectrum = spectral::Spectrum::blackbody(k);
    char name[64];
    std::snprintf(name, sizeof name, "blackbody %.0f K, baked float", k);
    out.push_back(make(name, "relative Y error", patch_error(lib, b, {Mode::kBaked, 0}), 1e-6));
    std::snprintf(name, sizeof name, "blackbody %.0f K, baked fixed", k);
    out.push_back(make(name, "relative Y error", patch_error_fixed(lib, b), 1e-5));
  }
  // The Planckian locus at 1000 K (CIE 15:2004 / Wyszecki & Stiles): x = 0.6528, y = 0.3444.
  const spectral::Chromaticity c = spectral::chromaticity_of(
      spectral::reference_xyz(lib.observer(), spectral::Spectrum::blackbody(1000)));
  out.push_back(make("blackbody 1000 K chromaticity", "|xy - Planckian locus|",
                     std::max(std::fabs(c.x - 0.6528), std::fabs(c.y - 0.3444)), 1e-3));
  Material black;
  const Light d65 = light_of(lib, "CIE-D65", {0, 0, -1});
  const Plans p = plans(lib, black, d65);
  const double y = std::fabs(p.reference->shade(0, input({0, 0, 1}, {0, 0, 5})).y) +
                   std::fabs(p.baked->shade(0, input({0, 0, 1}, {0, 0, 5})).y) +
                   std::fabs(fixed_y(p, input({0, 0, 1}, {0, 0, 5})));
  out.push_back(make("zero spectra (k_d = k_s = 0): black in every mode", "|Y|", y, 0));
}

// --- Geometry --------------------------------------------------------------------------------

struct CountShader {
  using Color = uint8_t;
  std::vector<uint32_t>* hits;
  int32_t width;
  Color clear_color() const { return 0; }
  Color shade(const raster::Fragment& f) const {
    ++(*hits)[size_t(f.y) * width + f.x];
    return 1;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};
struct NoTarget {
  void store(int32_t, int32_t, const uint8_t&) {}
};

struct PrimShader {
  using Color = uint32_t;
  Color clear_color() const { return 0xffffffffu; }
  Color shade(const raster::Fragment& f) const { return f.prim; }
  Color resolve(const Color* s, int) const { return s[0]; }
};
struct PrimTarget {
  std::vector<uint32_t>* out;
  int32_t width;
  void store(int32_t x, int32_t y, const uint32_t& p) { (*out)[size_t(y) * width + x] = p; }
};

// Renders window-space (or clip-space) triangles counting hits per pixel; returns the counts.
template <class Vertex>
std::vector<uint32_t> count(int32_t w, int32_t h, const std::vector<Vertex>& v,
                            raster::FrameStats* stats,
                            raster::DepthFunc func = raster::DepthFunc::kAlways,
                            std::vector<uint32_t>* winners = nullptr) {
  raster::RasterConfig c;
  c.width = w;
  c.height = h;
  c.depth_func = func;
  c.depth_write = func != raster::DepthFunc::kAlways;
  raster::size_for_scene(c, uint32_t(v.size()), uint32_t(v.size() / 3), raster::kTilePx);
  c.bin_chunks *= 4;
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  r.init(c, arena.data(), arena.size());
  std::vector<uint32_t> idx(v.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = uint32_t(i);
  r.begin_frame();
  if constexpr (std::is_same_v<Vertex, raster::ClipVertex>) {
    r.submit_clip(v.data(), uint32_t(v.size()), idx.data(), uint32_t(v.size() / 3), 0);
  } else {
    r.submit_window(v.data(), uint32_t(v.size()), idx.data(), uint32_t(v.size() / 3), 0);
  }
  std::vector<uint32_t> hits(size_t(w) * h);
  std::vector<unsigned char> ws(raster::tile_workspace_bytes<uint32_t>(c));
  CountShader shader{&hits, w};
  NoTarget t;
  for (uint32_t tile = 0; tile < r.tile_count(); ++tile)
    raster::render_tile(r, tile, ws.data(), shader, t);
  if (winners != nullptr) {
    winners->assign(size_t(w) * h, 0);
    PrimTarget pt{winners, w};
    for (uint32_t tile = 0; tile < r.tile_count(); ++tile)
      raster::render_tile(r, tile, ws.data(), PrimShader{}, pt);
  }
  *stats = r.stats();
  return hits;
}

void geometry(std::vector<StabilityCase>& out) {
  raster::FrameStats stats;
  {  // a million-triangle fan around a pixel centre: every pixel inside the disc once
    const int n = 1000000;
    std::vector<raster::WindowVertex> v;
    v.reserve(3 * size_t(n));
    const float cx = 128.5f, cy = 96.5f, radius = 90;
    for (int i = 0; i < n; ++i) {
      const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
      v.push_back({cx, cy, 0.5f});
      v.push_back({cx + radius * float(std::cos(a0)), cy + radius * float(std::sin(a0)), 0.5f});
      v.push_back({cx + radius * float(std::cos(a1)), cy + radius * float(std::sin(a1)), 0.5f});
    }
    const auto hits = count(256, 192, v, &stats);
    double bad = 0;
    for (int32_t y = 0; y < 192; ++y) {
      for (int32_t x = 0; x < 256; ++x) {
        const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
        const uint32_t h = hits[size_t(y) * 256 + x];
        if (d < radius - 1 && h != 1) ++bad;
        if (d > radius + 1 && h != 0) ++bad;
        if (h > 1) ++bad;
      }
    }
    out.push_back(
        make("1M-triangle fan: every pixel inside hit once", "pixels hit 0 or 2+ times", bad, 0));
  }
  {  // sub-pixel triangles tiling a square: 0.3-pixel cells
    std::vector<raster::WindowVertex> v;
    const float s = 0.3f;
    for (int j = 0; j < 100; ++j) {
      for (int i = 0; i < 100; ++i) {
        const float x = 10 + i * s, y = 10 + j * s;
        v.insert(v.end(), {{x, y, 0.5f},
                           {x + s, y, 0.5f},
                           {x + s, y + s, 0.5f},
                           {x, y, 0.5f},
                           {x + s, y + s, 0.5f},
                           {x, y + s, 0.5f}});
      }
    }
    const auto hits = count(64, 64, v, &stats);
    double bad = 0;
    for (uint32_t h : hits) bad += h > 1;
    size_t inside = 0;
    for (int32_t y = 11; y < 39; ++y)
      for (int32_t x = 11; x < 39; ++x) inside += hits[size_t(y) * 64 + x] == 1;
    out.push_back(make("sub-pixel triangles (0.3 px) tiling a square: no holes, no doubles",
                       "pixels wrong", bad + double(28 * 28 - inside), 0));
  }
  {  // slivers thinner than a subpixel and vertices 1e7 pixels away: nothing spurious
    std::vector<raster::WindowVertex> v = {
        {1, 1, 0.5f},         {60, 60, 0.5f},      {60.001f, 60.001f, 0.5f},
        {-1e7f, -1e7f, 0.5f}, {1e7f, -1e7f, 0.5f}, {0, 1e7f, 0.5f}};
    const auto hits = count(64, 64, v, &stats);
    double bad = 0;
    for (uint32_t h : hits)
      bad += h != 1;  // the huge triangle covers everything once; the sliver nothing
    out.push_back(make("sliver below 1/256 px and a triangle reaching 1e7 px",
                       "pixels not hit exactly once", bad, 0));
  }
  {  // a vertex at w = 1e-7 (almost at the eye) and one behind it: clipped, finite, bounded
    const std::vector<raster::ClipVertex> near_eye = {
        {-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.5f, 0.5e-7f, 1e-7f}};
    const std::vector<raster::ClipVertex> behind = {
        {-0.5f, 0.6f, 0.5f, 1}, {0.5f, 0.6f, 0.5f, 1}, {0, 0.9f, 0.5f, -1}};
    double bad = 0;
    size_t covered = 0;
    for (const auto* tri : {&near_eye, &behind}) {
      const auto hits = count(64, 64, *tri, &stats);
      bad += stats.non_finite + (stats.clipped != 1);
      for (uint32_t h : hits) {
        bad += h > 1;
        covered += tri == &near_eye && h > 0;
      }
    }
    bad += covered < 64 * 64 / 4;  // the near-eye triangle reaches far up the frame
    out.push_back(
        make("w near 0 and behind the eye: clipped, no NaN, no doubles", "violations", bad, 0));
  }
  {  // depth ties: the same triangle twice; kLess keeps the first, kLessEqual the second
    const std::vector<raster::WindowVertex> v = {{2, 2, 0.4f}, {60, 4, 0.4f}, {30, 60, 0.4f},
                                                 {2, 2, 0.4f}, {60, 4, 0.4f}, {30, 60, 0.4f}};
    std::vector<uint32_t> less, less_equal;
    count(64, 64, v, &stats, raster::DepthFunc::kLess, &less);
    count(64, 64, v, &stats, raster::DepthFunc::kLessEqual, &less_equal);
    double bad = 0;
    size_t covered = 0;
    for (size_t i = 0; i < less.size(); ++i) {
      if (less[i] == 0xffffffffu) continue;
      ++covered;
      bad += less[i] != 0 || less_equal[i] != 1;
    }
    bad += covered < 1000;
    out.push_back(
        make("depth ties: less keeps the first, less-equal the second", "pixels wrong", bad, 0));
  }
}

}  // namespace

std::vector<StabilityCase> run_stability(const platform::SpectralLibrary& lib) {
  std::vector<StabilityCase> out;
  shininess(out);
  mirror_peak(lib, out);
  grazing(lib, out);
  degenerate_vectors(lib, out);
  fresnel(lib, out);
  spectra(lib, out);
  stability_support::range_cases(lib, out);
  stability_support::dome_cases(lib, out);
  geometry(out);
  return out;
}

std::string stability_table(const std::vector<StabilityCase>& cases) {
  std::string s = "| case | measure | worst | tolerance | holds |\n|---|---|---|---|---|\n";
  char buf[512];
  for (const StabilityCase& c : cases) {
    std::snprintf(buf, sizeof buf, "| %s | %s | %.3g | %.3g | %s |\n", c.name.c_str(),
                  c.measure.c_str(), c.worst, c.tolerance, c.holds ? "yes" : "NO");
    s += buf;
  }
  return s;
}

}  // namespace spectrast::verify
