// The renderer's colour-only shaders, for frames that ask for no AOV: a 12-byte tile sample, and
// for baked and sampled float a block of one triangle's fragments shaded at once
// (spectral/bake_block.h), into linear RGB or 8-bit sRGB.
#pragma once

#include <cstring>

#include "raster/tile_renderer.h"
#include "scene/scene_shader.h"
#include "spectral/bake_block.h"
#include "spectral/srgb8.h"

namespace spectrast::scene::shading {

// The colour alone, when the frame asks for no AOV: a quarter of Pixel's bytes to clear, shade
// into and resolve per sample.
struct RgbPixel {
  float rgb[3];
};

// Float shading of the colour alone, one fragment at a time.
struct RgbShader {
  using Color = RgbPixel;
  using Full = SceneShader<ShaderOutput::kFloatRgb>;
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

// Baked or sampled float, perspective camera: a block of one triangle's fragments at once,
// through the frame plan's block kernels (bake_block.h, four lanes at a time) where it has them
// for the material, else its one-point kernel fragment by fragment.
struct RgbBlockShader : RgbShader {
  static constexpr raster::ShaderHooks kTileHooks{.shade_block = true};
  float rgb_from_xyz[3][3];  // the output transform, in the block path's precision

  void shade_block(const raster::FragmentBlock& f, Color* out) const {
    static_assert(raster::kFragmentBlock <= spectral::kShadingBlock);
    const ShadeContext& x = *full.ctx;
    const int n = f.count;
    spectral::ShadingBlock in;
    in.count = n;
    in.ex = x.eye.x, in.ey = x.eye.y, in.ez = x.eye.z;
    const uint32_t* v = &(*x.indices)[3 * size_t(f.prim)];
    const glm::vec3 p[3] = {(*x.positions)[v[0]], (*x.positions)[v[1]], (*x.positions)[v[2]]};
    const glm::vec3 nv[3] = {(*x.normals)[v[0]], (*x.normals)[v[1]], (*x.normals)[v[2]]};
    const float *b0 = f.bary[0], *b1 = f.bary[1], *b2 = f.bary[2];
    for (int i = 0; i < n; ++i) {
      in.px[i] = b0[i] * p[0].x + b1[i] * p[1].x + b2[i] * p[2].x;
      in.py[i] = b0[i] * p[0].y + b1[i] * p[1].y + b2[i] * p[2].y;
      in.pz[i] = b0[i] * p[0].z + b1[i] * p[1].z + b2[i] * p[2].z;
      in.nx[i] = b0[i] * nv[0].x + b1[i] * nv[1].x + b2[i] * nv[2].x;
      in.ny[i] = b0[i] * nv[0].y + b1[i] * nv[1].y + b2[i] * nv[2].y;
      in.nz[i] = b0[i] * nv[0].z + b1[i] * nv[1].z + b2[i] * nv[2].z;
    }
    spectral::XyzBlock xyz;
    const uint32_t material = (*x.material_of)[f.prim];
    if (const spectral::SpectralTexture* texture = kd_texture_of(x, material)) {
      shade_textured(f, in, *texture, material, &xyz);
    } else {
      x.plan->shade_block(material, in, &xyz);
    }
    const float(*m)[3] = rgb_from_xyz;
    spectral::XyzBlock rgb;  // the output's channels, lane by lane, then interleaved
    for (int i = 0; i < n; ++i) {
      rgb.x[i] = m[0][0] * xyz.x[i] + m[0][1] * xyz.y[i] + m[0][2] * xyz.z[i];
      rgb.y[i] = m[1][0] * xyz.x[i] + m[1][1] * xyz.y[i] + m[1][2] * xyz.z[i];
      rgb.z[i] = m[2][0] * xyz.x[i] + m[2][1] * xyz.y[i] + m[2][2] * xyz.z[i];
    }
    for (int i = 0; i < n; ++i) out[i] = {{rgb.x[i], rgb.y[i], rgb.z[i]}};
  }

  // A textured material's block, a point at a time (the plan's block kernels take the material's
  // own k_d).
  void shade_textured(const raster::FragmentBlock& f, const spectral::ShadingBlock& in,
                      const spectral::SpectralTexture& texture, uint32_t material,
                      spectral::XyzBlock* xyz) const {
    const ShadeContext& x = *full.ctx;
    const TriangleTexcoords& t = (*x.texcoords)[f.prim];
    for (int i = 0; i < in.count; ++i) {
      const float b[3] = {f.bary[0][i], f.bary[1][i], f.bary[2][i]};
      const spectral::Xyz v = x.plan->shade_textured(
          material,
          {{in.px[i], in.py[i], in.pz[i]}, {in.nx[i], in.ny[i], in.nz[i]}, {in.ex, in.ey, in.ez}},
          texture_footprint_at(t, b, texture.shape));
      xyz->x[i] = float(v.x), xyz->y[i] = float(v.y), xyz->z[i] = float(v.z);
    }
  }
};

struct RgbTarget {
  static constexpr raster::TargetHooks kTileHooks{.store_row = true};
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

// The frame for a display: each resolved tile row encoded to 8-bit sRGB (the image's colour
// space is sRGB; Renderer::render checks).
struct Srgb8Target {
  static constexpr raster::TargetHooks kTileHooks{.store_row = true};
  Frame* frame;
  const spectral::Srgb8Encoder* encode;
  void store(int32_t x, int32_t y, const RgbPixel& c) { store_row(x, y, &c, 1); }
  void store_row(int32_t x, int32_t y, const RgbPixel* c, int32_t n) {
    uint8_t* to = &frame->srgb8[3 * (size_t(y) * frame->width + x)];
    for (int32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) to[3 * i + k] = (*encode)(c[i].rgb[k]);
    }
  }
};

}  // namespace spectrast::scene::shading
