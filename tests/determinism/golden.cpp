// Prints digests of the integer paths (the rasterizer's coverage and interpolation, the
// fixed-point shading kernels) on inputs made from integers only, so a host build and a cross
// build can be compared: the same source must give the same bits on every architecture.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "raster/rasterizer.h"
#include "raster/tile_renderer.h"
#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/interpolate.h"
#include "spectral/fixed/kernels.h"
#include "spectral/fixed/mcu_kernels.h"

namespace {

using namespace spectrast;

struct Lcg {
  uint64_t state;
  uint32_t next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return uint32_t(state >> 33);
  }
  int32_t range(int32_t lo, int32_t hi) { return lo + int32_t(next() % uint32_t(hi - lo)); }
};

struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void add(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
};

struct Sample {
  float b0, b1, b2, depth;
  uint32_t prim;
};

struct Shader {
  using Color = Sample;
  Color clear_color() const { return {0, 0, 0, 1, 0xffffffffu}; }
  Color shade(const raster::Fragment& f) const {
    return {f.bary[0], f.bary[1], f.bary[2], f.depth, f.prim};
  }
  Color resolve(const Color* s, int n) const {
    Color r{0, 0, 0, 0, s[0].prim};
    for (int i = 0; i < n; ++i) {
      r.b0 += s[i].b0;
      r.b1 += s[i].b1;
      r.b2 += s[i].b2;
      r.depth += s[i].depth;
    }
    return r;
  }
};

struct Target {
  Fnv* fnv;
  void store(int32_t x, int32_t y, const Sample& s) {
    fnv->add(&x, 4);
    fnv->add(&y, 4);
    fnv->add(&s, sizeof s);
  }
};

// samples = 1 takes the single-sample block path (raster/block_lanes.h), 4 the multisampled one.
uint64_t raster_digest(int32_t samples) {
  raster::RasterConfig c;
  c.width = 211;
  c.height = 157;
  c.samples = samples;
  c.cull = raster::CullMode::kNone;
  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(c));
  raster::Rasterizer r;
  if (r.init(c, arena.data(), arena.size()) != raster::ConfigError::kOk) return 0;
  Lcg lcg{42};
  std::vector<raster::WindowVertex> wv;
  std::vector<raster::ClipVertex> cv;
  std::vector<uint32_t> idx;
  for (uint32_t i = 0; i < 3 * 600; ++i) {  // 1/256-pixel positions, some far outside
    wv.push_back({lcg.range(-20000, 74000) / 256.0f, lcg.range(-20000, 60000) / 256.0f,
                  lcg.range(0, 1024) / 1024.0f});
    cv.push_back({lcg.range(-2048, 2048) / 1024.0f, lcg.range(-2048, 2048) / 1024.0f,
                  lcg.range(0, 1024) / 1024.0f, lcg.range(-256, 2048) / 1024.0f});
    idx.push_back(i);
  }
  r.begin_frame();
  r.submit_window(wv.data(), uint32_t(wv.size()), idx.data(), 600, 0);
  r.submit_clip(cv.data(), uint32_t(cv.size()), idx.data(), 600, 600);
  std::vector<unsigned char> ws(raster::tile_workspace_bytes<Sample>(c));
  Fnv fnv;
  Target target{&fnv};
  Shader shader;
  for (uint32_t t = 0; t < r.tile_count(); ++t)
    raster::render_tile(r, t, ws.data(), shader, target);
  fnv.add(&r.stats(), sizeof(raster::FrameStats));
  return fnv.h;
}

uint64_t fixed_digest() {
  namespace fx = spectral::fixed;
  Lcg lcg{7};
  static fx::BakedMaterial baked;
  static fx::SampledMaterial sampled;
  static fx::SampledLights weights;
  baked.model = spectral::Model::kBlinn;
  baked.specular = spectral::BakedSpecular::kTable;
  baked.has_diffuse = true;
  baked.shininess_q8 = 200 * 256;
  sampled.model = spectral::Model::kPhong;
  sampled.specular = spectral::SpecularKind::kConductor;
  sampled.has_diffuse = true;
  sampled.shininess_q8 = 80 * 256;
  sampled.count = 24;
  weights.count = 2;
  weights.samples = 24;
  for (auto& p : baked.pair) {
    for (int k = 0; k < 3; ++k) {
      p.kd[k] = lcg.range(0, fx::kOne24);
      p.ks[k] = lcg.range(0, fx::kOne24);
      for (auto& row : p.table) row[k] = lcg.range(0, fx::kOne24);
    }
  }
  for (uint32_t i = 0; i < sampled.count; ++i) {
    sampled.kd[i] = lcg.range(0, fx::kOne30);
    sampled.ks[i] = lcg.range(0, fx::kOne30);
    for (auto& f : sampled.fresnel[i]) f = lcg.range(0, fx::kOne30);
    for (uint32_t l = 0; l < 2; ++l)
      for (int k = 0; k < 3; ++k)
        weights.weight[l][i][k] = lcg.range(-fx::kOne24 / 8, fx::kOne24 / 4);
  }
  // The fast tier's table from integers (make_power_table uses libm, which is not the point here).
  static fx::PowerTable power;
  power.lo = fx::kOne30 / 2;
  power.scale = 0x80000000u + lcg.next();
  power.shift = 29;
  for (auto& v : power.value) v = lcg.range(0, fx::kOne30);
  fx::Lights lights;
  lights.count = 2;
  lights.light[0] = {spectral::LightType::kDirectional, {0, 0, fx::kOne30}, {0, 0, 0}};
  fx::normalize(lights.light[0].to_light);
  lights.light[1] = {
      spectral::LightType::kPoint, {0, 0, 0}, {3 * fx::kOne16, 2 * fx::kOne16, 4 * fx::kOne16}};
  Fnv fnv;
  for (int i = 0; i < 20000; ++i) {
    const fx::ShadingInput in{
        {lcg.range(-fx::kOne16, fx::kOne16), lcg.range(-fx::kOne16, fx::kOne16), 0},
        {lcg.range(-1000, 1000), lcg.range(-1000, 1000), lcg.range(1, 2000)},
        {lcg.range(-3 * fx::kOne16, 3 * fx::kOne16), 0, 5 * fx::kOne16}};
    const fx::Rgb24 a =
        fx::shade_baked<spectral::Model::kBlinn, spectral::BakedSpecular::kTable, true>(in, baked,
                                                                                        lights);
    const fx::Rgb24 b =
        fx::shade_sampled<spectral::Model::kPhong, spectral::SpecularKind::kConductor, true>(
            in, sampled, weights, lights);
    const fx::Rgb24 c =
        fx::shade_baked_fast<spectral::Model::kBlinn, spectral::BakedSpecular::kTable, true>(
            in, baked, power, lights);
    const fx::Rgb24 e =
        fx::shade_baked_fast<spectral::Model::kPhong, spectral::BakedSpecular::kConstant, true>(
            in, baked, power, lights);
    const fx::Rgb24 g =
        fx::shade_baked_mcu<spectral::Model::kBlinn, spectral::BakedSpecular::kTable, true>(
            fx::mcu_input(in), baked, power, lights);
    const fx::Rgb24 h =
        fx::shade_baked_mcu<spectral::Model::kPhong, spectral::BakedSpecular::kConstant, true>(
            fx::mcu_input(in), baked, power, lights);
    const int32_t w[3] = {lcg.range(0, fx::kOne30), lcg.range(0, fx::kOne30),
                          lcg.range(0, fx::kOne30)};
    const fx::Vec3 m = fx::interpolate_fast(w, in.position, in.normal, in.eye);
    const fx::Vec3i mi =
        fx::interpolate_mcu(w, {int32_t(in.position.x), int32_t(in.position.y), 0},
                            {int32_t(in.normal.x), int32_t(in.normal.y), int32_t(in.normal.z)},
                            {int32_t(in.eye.x), 0, int32_t(in.eye.z)});
    fnv.add(&a, sizeof a);
    fnv.add(&b, sizeof b);
    fnv.add(&c, sizeof c);
    fnv.add(&e, sizeof e);
    fnv.add(&m, sizeof m);
    fnv.add(&g, sizeof g);
    fnv.add(&h, sizeof h);
    fnv.add(&mi, sizeof mi);
    // Separate statements: the order in which function arguments are evaluated is unspecified.
    const uint64_t d = uint64_t(lcg.next()) << (lcg.next() % 31);
    const uint32_t n = 256 + lcg.next() % (1u << 28);
    const uint32_t p = fx::pow_q30(d, n);
    fnv.add(&p, sizeof p);
  }
  return fnv.h;
}

}  // namespace

int main() {
  std::printf("raster 4x %016llx\nraster 1x %016llx\nfixed %016llx\n",
              static_cast<unsigned long long>(raster_digest(4)),
              static_cast<unsigned long long>(raster_digest(1)),
              static_cast<unsigned long long>(fixed_digest()));
  return 0;
}
