// The renderer's colour-only shaders, for frames that ask for no AOV: a 12-byte tile sample, and
// for baked float a block of one triangle's fragments shaded at once (spectral/bake_block.h).
#pragma once

#include <cstring>

#include "raster/tile_renderer.h"
#include "scene/scene_shader.h"
#include "spectral/bake_block.h"

namespace spectrast::scene::shading {

// The colour alone, when the frame asks for no AOV: a quarter of Pixel's bytes to clear, shade
// into and resolve per sample.
struct RgbPixel {
  float rgb[3];
};

// Float shading of the colour alone, one fragment at a time.
struct RgbShader {
  using Color = RgbPixel;
  using Full = SceneShader<false, false>;
  Full full;

  Color clear_color() const { return {{0, 0, 0}}; }
  Color shade(const raster::Fragment& f) const {
    const typename Full::Color c = full.shade(f);
    return {{c.rgb[0], c.rgb[1], c.rgb[2]}};
  }
  Color resolve(const Color* s, int count) const {
    Color r = s[0];
    for (int i = 1; i < count; ++i) {
      for (int k = 0; k < 3; ++k) r.rgb[k] += s[i].rgb[k];
    }
    const float inv = 1.0f / float(count);
    for (float& v : r.rgb) v *= inv;
    return r;
  }
};

// Baked float, perspective camera: a block of one triangle's fragments at once, through the
// frame plan's block kernels (bake_block.h), which the compiler vectorises.
struct RgbBlockShader : RgbShader {
  float rgb_from_xyz[3][3];  // the output transform, in the block path's precision

  void shade_block(const raster::Fragment* f, int n, Color* out) const {
    static_assert(raster::kFragmentBlock <= spectral::kShadingBlock);
    const ShadeContext& x = *full.ctx;
    spectral::ShadingBlock in;
    in.count = n;
    in.ex = x.eye.x, in.ey = x.eye.y, in.ez = x.eye.z;
    const uint32_t* v = &(*x.indices)[3 * size_t(f[0].prim)];  // one triangle per block
    const glm::vec3* p = x.positions->data();
    const glm::vec3* nv = x.normals->data();
    for (int i = 0; i < n; ++i) {
      const float* b = f[i].bary;
      in.px[i] = b[0] * p[v[0]].x + b[1] * p[v[1]].x + b[2] * p[v[2]].x;
      in.py[i] = b[0] * p[v[0]].y + b[1] * p[v[1]].y + b[2] * p[v[2]].y;
      in.pz[i] = b[0] * p[v[0]].z + b[1] * p[v[1]].z + b[2] * p[v[2]].z;
      in.nx[i] = b[0] * nv[v[0]].x + b[1] * nv[v[1]].x + b[2] * nv[v[2]].x;
      in.ny[i] = b[0] * nv[v[0]].y + b[1] * nv[v[1]].y + b[2] * nv[v[2]].y;
      in.nz[i] = b[0] * nv[v[0]].z + b[1] * nv[v[1]].z + b[2] * nv[v[2]].z;
    }
    spectral::XyzBlock xyz;
    x.plan->shade_block((*x.material_of)[f[0].prim], in, &xyz);
    const float(*m)[3] = rgb_from_xyz;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k)
        out[i].rgb[k] = m[k][0] * xyz.x[i] + m[k][1] * xyz.y[i] + m[k][2] * xyz.z[i];
    }
  }
};

struct RgbTarget {
  Frame* frame;
  void store(int32_t x, int32_t y, const RgbPixel& c) {
    float* to = &frame->rgb[3 * (size_t(y) * frame->width + x)];
    to[0] = c.rgb[0], to[1] = c.rgb[1], to[2] = c.rgb[2];
  }
  // RgbPixel is the frame's own layout: a tile row is one copy.
  void store_row(int32_t x, int32_t y, const RgbPixel* c, int32_t n) {
    static_assert(sizeof(RgbPixel) == 3 * sizeof(float));
    std::memcpy(&frame->rgb[3 * (size_t(y) * frame->width + x)], c, size_t(n) * sizeof(RgbPixel));
  }
};

}  // namespace spectrast::scene::shading
