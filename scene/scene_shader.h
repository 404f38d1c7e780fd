// The renderer's shaders for the tile renderer (raster/tile_renderer.h): every output a frame
// can ask for (float or fixed-point RGB, XYZ, depth, primitive id, per-band radiance) per
// fragment, and the target that stores a resolved pixel of them into the Frame.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include "raster/vertex.h"
#include "scene/renderer.h"
#include "scene/texture_lookup.h"
#include "spectral/fixed/interpolate.h"
#include "spectral/frame_plan.h"

namespace spectrast::scene::shading {

struct Pixel {
  int32_t rgb24[3];  // fixed path only
  float rgb[3];
  float xyz[3];
  float depth;
  uint32_t prim;
};
struct SpectralPixel : Pixel {
  float radiance[spectral::kMaxSamples];
};

// Everything a shader reads, shared by the four shader variants.
struct ShadeContext {
  const std::vector<glm::vec3>* positions;
  const std::vector<glm::vec3>* normals;
  const std::vector<spectral::fixed::Vec3>* positions_q16;
  const std::vector<spectral::fixed::Vec3>* normals_q30;
  spectral::fixed::Vec3 eye_q16;
  const std::vector<uint32_t>* indices;
  const std::vector<uint32_t>* material_of;
  const spectral::FramePlan* plan;
  const spectral::fixed::FixedPlan* fixed;
  spectral::Mat3 xyz_from_rgb;
  spectral::OutputTransform output;
  glm::vec3 eye;
  bool screen;
  float near_plane, far_plane;
  uint32_t sample_count;
  // Fixed path: samples whose output saturated Q8.24 in some channel (rare outside a scene far
  // brighter than its exposure, so the shared counter is not contended in ordinary frames).
  std::atomic<uint64_t>* saturated;
  // Per triangle, of those with a textured material: texture coordinates and derivatives
  // (texture_lookup.h), prepared with the frame's vertices.
  const std::vector<TriangleTexcoords>* texcoords;
};

// The kd texture of material m, or null.
inline const spectral::SpectralTexture* kd_texture_of(const ShadeContext& x, uint32_t m) {
  return x.plan->prepared_material(m).kd_texture;
}

// True when a fixed-point kernel's output reached the Q8.24 limit in a channel: it saturated.
inline bool saturated(const spectral::fixed::Rgb24& q) {
  const auto at_limit = [](int32_t v) { return v == INT32_MAX || v == INT32_MIN; };
  return at_limit(q.r) || at_limit(q.g) || at_limit(q.b);
}

// A resolved pixel's colour from count samples (a Color with rgb24 and rgb): the integer mean of
// the Q8.24 values, as firmware takes it, and the float mean of the float values, into *r.
template <class Color>
void resolve_colour(const Color* s, int count, Color* r) {
  int64_t q[3] = {s[0].rgb24[0], s[0].rgb24[1], s[0].rgb24[2]};
  float rgb[3] = {s[0].rgb[0], s[0].rgb[1], s[0].rgb[2]};
  for (int i = 1; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      q[k] += s[i].rgb24[k];
      rgb[k] += s[i].rgb[k];
    }
  }
  const float inv = 1.0f / float(count);
  for (int k = 0; k < 3; ++k) {
    r->rgb24[k] = int32_t(q[k] / count);
    r->rgb[k] = rgb[k] * inv;
  }
}

// What a SceneShader computes and writes: float RGB, the fixed-point kernels' RGB, or every
// spectral band (the spectral EXR). Fixed point with bands does not exist, so it is not a choice.
enum class ShaderOutput : uint8_t { kFloatRgb, kFixedRgb, kSpectralBands };

template <ShaderOutput kOutput>
struct SceneShader {
  static constexpr bool kSpectral = kOutput == ShaderOutput::kSpectralBands;
  static constexpr bool kFixed = kOutput == ShaderOutput::kFixedRgb;
  using Color = std::conditional_t<kSpectral, SpectralPixel, Pixel>;
  const ShadeContext* ctx;

  Color clear_color() const {
    Color c{};
    c.depth = std::numeric_limits<float>::infinity();
    c.prim = kNoPrimitive;
    return c;
  }

  Color shade(const raster::Fragment& f) const {
    const ShadeContext& x = *ctx;
    const uint32_t* v = &(*x.indices)[3 * size_t(f.prim)];
    if constexpr (kFixed) {
      if (!x.screen) return shade_fixed(f, v);
    }
    const glm::vec3 p = f.bary[0] * (*x.positions)[v[0]] + f.bary[1] * (*x.positions)[v[1]] +
                        f.bary[2] * (*x.positions)[v[2]];
    glm::vec3 n = f.bary[0] * (*x.normals)[v[0]] + f.bary[1] * (*x.normals)[v[1]] +
                  f.bary[2] * (*x.normals)[v[2]];
    glm::vec3 eye = x.eye;
    if (x.screen) {  // orthographic view along +z: surfaces face the viewer
      eye = p - glm::vec3(0, 0, 1000);
      if (n.z > 0) n = -n;
    }
    const spectral::ShadingInput<float> in{{p.x, p.y, p.z}, {n.x, n.y, n.z}, {eye.x, eye.y, eye.z}};
    const uint32_t m = (*x.material_of)[f.prim];
    Color c{};
    spectral::Xyz xyz, rgb;
    if constexpr (kFixed) {
      const spectral::fixed::Rgb24 q = x.fixed->shade(m, spectral::fixed::to_fixed(in));
      if (saturated(q)) x.saturated->fetch_add(1, std::memory_order_relaxed);
      c.rgb24[0] = q.r, c.rgb24[1] = q.g, c.rgb24[2] = q.b;
      rgb = {spectral::fixed::from_fixed(q.r, 24), spectral::fixed::from_fixed(q.g, 24),
             spectral::fixed::from_fixed(q.b, 24)};
      xyz = x.xyz_from_rgb * rgb;
    } else {
      const spectral::SpectralTexture* texture = kd_texture_of(x, m);
      spectral::TextureFootprint kd_at;
      if (texture != nullptr)
        kd_at = texture_footprint_at((*x.texcoords)[f.prim], f.bary, texture->shape);
      if constexpr (kSpectral) {
        xyz = x.plan->shade_radiance(m, in, c.radiance, texture != nullptr ? &kd_at : nullptr);
      } else {
        xyz = texture != nullptr ? x.plan->shade_textured(m, in, kd_at) : x.plan->shade(m, in);
      }
      rgb = x.output.rgb(xyz);
    }
    c.rgb[0] = float(rgb.x);
    c.rgb[1] = float(rgb.y);
    c.rgb[2] = float(rgb.z);
    c.xyz[0] = float(xyz.x);
    c.xyz[1] = float(xyz.y);
    c.xyz[2] = float(xyz.z);
    // View depth from window z of the zero-to-one perspective: d = n f / (f - z (f - n)).
    c.depth = x.screen ? f.depth
                       : x.near_plane * x.far_plane /
                             (x.far_plane - f.depth * (x.far_plane - x.near_plane));
    c.prim = f.prim;
    return c;
  }

  // The fixed path interpolates in integers (fixed/interpolate.h), exactly as firmware does.
  Color shade_fixed(const raster::Fragment& f, const uint32_t* v) const {
    namespace fx = spectral::fixed;
    const ShadeContext& x = *ctx;
    int32_t w[3];
    fx::bary_q30(f.bary, w);
    const fx::ShadingInput in{
        x.fixed->interpolate(w, (*x.positions_q16)[v[0]], (*x.positions_q16)[v[1]],
                             (*x.positions_q16)[v[2]]),
        x.fixed->interpolate(w, (*x.normals_q30)[v[0]], (*x.normals_q30)[v[1]],
                             (*x.normals_q30)[v[2]]),
        x.eye_q16};
    const fx::Rgb24 q = x.fixed->shade((*x.material_of)[f.prim], in);
    if (saturated(q)) x.saturated->fetch_add(1, std::memory_order_relaxed);
    Color c{};
    c.rgb24[0] = q.r, c.rgb24[1] = q.g, c.rgb24[2] = q.b;
    const spectral::Xyz rgb{fx::from_fixed(q.r, 24), fx::from_fixed(q.g, 24),
                            fx::from_fixed(q.b, 24)};
    const spectral::Xyz xyz = x.xyz_from_rgb * rgb;
    const double vals[6] = {rgb.x, rgb.y, rgb.z, xyz.x, xyz.y, xyz.z};
    for (int k = 0; k < 3; ++k) {
      c.rgb[k] = float(vals[k]);
      c.xyz[k] = float(vals[3 + k]);
    }
    c.depth = x.near_plane * x.far_plane / (x.far_plane - f.depth * (x.far_plane - x.near_plane));
    c.prim = f.prim;
    return c;
  }

  Color resolve(const Color* s, int count) const {
    Color r = s[0];
    resolve_colour(s, count, &r);
    for (int i = 1; i < count; ++i) {
      for (int k = 0; k < 3; ++k) r.xyz[k] += s[i].xyz[k];
      if constexpr (kSpectral) {
        for (uint32_t b = 0; b < ctx->sample_count; ++b) r.radiance[b] += s[i].radiance[b];
      }
      if (s[i].depth < r.depth) {  // AOVs from the nearest sample
        r.depth = s[i].depth;
        r.prim = s[i].prim;
      }
    }
    const float inv = 1.0f / float(count);
    for (int k = 0; k < 3; ++k) r.xyz[k] *= inv;
    if constexpr (kSpectral) {
      for (uint32_t b = 0; b < ctx->sample_count; ++b) r.radiance[b] *= inv;
    }
    return r;
  }
};

template <class Color>
struct FrameTarget {
  Frame* frame;
  uint32_t sample_count;
  void store(int32_t x, int32_t y, const Color& c) {
    const size_t i = size_t(y) * frame->width + x;
    for (int k = 0; k < 3; ++k) frame->rgb[3 * i + k] = c.rgb[k];
    if (!frame->rgb24.empty()) {
      for (int k = 0; k < 3; ++k) frame->rgb24[3 * i + k] = c.rgb24[k];
    }
    if (!frame->xyz.empty()) {
      for (int k = 0; k < 3; ++k) frame->xyz[3 * i + k] = c.xyz[k];
    }
    if (!frame->depth.empty()) frame->depth[i] = c.depth;
    if (!frame->primid.empty()) frame->primid[i] = c.prim;
    if constexpr (std::is_same_v<Color, SpectralPixel>) {
      for (uint32_t b = 0; b < sample_count; ++b)
        frame->spectral[i * sample_count + b] = c.radiance[b];
    }
  }
};

}  // namespace spectrast::scene::shading
