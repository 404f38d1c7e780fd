// The renderer's fixed-point shader for frames that ask for no AOV (perspective camera): the
// Q8.24 colour and its float value alone in a 24-byte tile sample, and a block of one triangle's
// fragments shaded at once through FixedPlan::shade_triangle, so the triangle's vertices, its
// material's kernel and the tier are looked up once a block instead of once a fragment. The
// frame is the same bits as SceneShader<kFixedRgb>'s (the same weights, interpolation, kernel and
// resolve).
#pragma once

#include <cstdint>

#include "raster/tile_renderer.h"
#include "scene/scene_shader.h"
#include "spectral/fixed/interpolate.h"

namespace spectrast::scene::shading {

struct FixedRgbPixel {
  int32_t rgb24[3];  // Q8.24
  float rgb[3];      // its value, as SceneShader<kFixedRgb> stores it
};

// float(from_fixed(q, 24)) in one rounding: q 2^-24 is exact in double, and so is the power of
// two's scaling in float, so both round the same exact value once to float.
inline float value_q24(int32_t q) {
  return float(q) * 0x1p-24f;
}

struct FixedBlockShader {
  using Color = FixedRgbPixel;
  static constexpr raster::ShaderHooks kTileHooks{.shade_block = true};
  const ShadeContext* ctx;

  Color clear_color() const { return {}; }

  Color shade(const raster::Fragment& f) const {
    raster::FragmentBlock b;
    b.prim = f.prim;
    b.count = 1;
    for (int k = 0; k < 3; ++k) b.bary[k][0] = f.bary[k];
    Color c;
    shade_block(b, &c);
    return c;
  }

  void shade_block(const raster::FragmentBlock& f, Color* out) const {
    namespace fx = spectral::fixed;
    const ShadeContext& x = *ctx;
    const uint32_t* v = &(*x.indices)[3 * size_t(f.prim)];
    const fx::Vec3 p[3] = {(*x.positions_q16)[v[0]], (*x.positions_q16)[v[1]],
                           (*x.positions_q16)[v[2]]};
    const fx::Vec3 n[3] = {(*x.normals_q30)[v[0]], (*x.normals_q30)[v[1]], (*x.normals_q30)[v[2]]};
    // The tile renderer's barycentrics lie in [0, 1] up to a few ulp, so the range tests of
    // bary_q30 are not needed (bary_q30_inside, as the firmware converts them).
    int32_t w[raster::kFragmentBlock][3];
    for (int i = 0; i < f.count; ++i) {
      const float bary[3] = {f.bary[0][i], f.bary[1][i], f.bary[2][i]};
      fx::bary_q30_inside(bary, w[i]);
    }
    fx::Rgb24 q[raster::kFragmentBlock];
    x.fixed->shade_triangle((*x.material_of)[f.prim], p, n, x.eye_q16, w, f.count, q);
    uint64_t saturated_here = 0;
    for (int i = 0; i < f.count; ++i) {
      saturated_here += saturated(q[i]) ? 1 : 0;
      out[i] = {{q[i].r, q[i].g, q[i].b},
                {value_q24(q[i].r), value_q24(q[i].g), value_q24(q[i].b)}};
    }
    if (saturated_here != 0) x.saturated->fetch_add(saturated_here, std::memory_order_relaxed);
  }

  // SceneShader<kFixedRgb>::resolve's colour.
  Color resolve(const Color* s, int count) const {
    Color r;
    resolve_colour(s, count, &r);
    return r;
  }
};

struct FixedRgbTarget {
  static constexpr raster::TargetHooks kTileHooks{.store_row = true, .store_fill = true};
  Frame* frame;
  void store(int32_t x, int32_t y, const FixedRgbPixel& c) { store_row(x, y, &c, 1); }
  void store_row(int32_t x, int32_t y, const FixedRgbPixel* c, int32_t n) {
    const size_t first = 3 * (size_t(y) * frame->width + x);
    float* rgb = &frame->rgb[first];
    int32_t* rgb24 = &frame->rgb24[first];
    for (int32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        rgb[3 * i + k] = c[i].rgb[k];
        rgb24[3 * i + k] = c[i].rgb24[k];
      }
    }
  }
  void store_fill(const raster::TileArea& a, const FixedRgbPixel& c) {
    for (int32_t y = a.y0; y < a.y1; ++y) {
      for (int32_t x = a.x0; x < a.x1; ++x) store(x, y, c);
    }
  }
};

}  // namespace spectrast::scene::shading
