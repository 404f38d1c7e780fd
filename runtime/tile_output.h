// The tile renderer's Shader and Target for the runtime (raster/tile_renderer.h's contract):
// a fragment's prim number finds its instance, meshlet and vertices; its colour goes to a strip
// buffer (or the framebuffer) whose first row is frame row y0.
#pragma once

#include <cstdint>

#include "raster/tile_resolve.h"
#include "raster/vertex.h"
#include "runtime/display_pack.h"
#include "runtime/instance_state.h"
#include "spectral/fixed/interpolate.h"

namespace spectrast::runtime {

struct RuntimeShader {
  using Color = fx::Rgb24;
  const Renderer::InstanceState* instances;

  Color clear_color() const { return {0, 0, 0}; }
  // The triangle's packed vertices interpolated in the microcontroller tier (interpolate_mcu)
  // and shaded by its instance's kernel, all in object space.
  Color shade(const raster::Fragment& f) const {
    const Renderer::InstanceState& s = instances[f.prim >> 24];
    const MeshletRecord& m = s.mesh.meshlets[(f.prim >> 7) & 0x1ffffu];
    const uint8_t* t = s.mesh.meshlet_triangles + m.first_triangle_byte + 3 * (f.prim & 127u);
    const uint32_t* to_mesh = s.mesh.meshlet_vertices + m.first_vertex;
    const PackedVertex& a = s.mesh.vertices[to_mesh[t[0]]];
    const PackedVertex& b = s.mesh.vertices[to_mesh[t[1]]];
    const PackedVertex& c = s.mesh.vertices[to_mesh[t[2]]];
    int32_t w[3];
    fx::bary_q30_inside(f.bary, w);
    // Positions as Q16.16 of the grid space and normals at their 16-bit scale, as they are
    // (asset_format.h's PackedVertex).
    const auto vec = [](const int16_t* v) { return fx::Vec3i{v[0], v[1], v[2]}; };
    const fx::McuInput in =
        fx::mcu_input(fx::interpolate_mcu(w, vec(a.position), vec(b.position), vec(c.position)),
                      fx::interpolate_mcu(w, vec(a.normal), vec(b.normal), vec(c.normal)), s.eye);
    return s.kernel(in, s.material, *s.power, s.lights);
  }
  void shade_to(const raster::Fragment& f, Color* out) const { *out = shade(f); }
  // One sample a pixel (the runtime's raster config): the tile job never averages.
  Color resolve(const Color* s, int) const { return s[0]; }
};

// The pixel format is a template parameter, chosen once per pass (Renderer::render_window), not
// per pixel.
template <PixelFormat kFormat>
struct StripTarget {
  static constexpr int32_t kBytes = kFormat == PixelFormat::kXrgb8888 ? 4
                                    : kFormat == PixelFormat::kRgb888 ? 3
                                                                      : 2;
  const DisplayTables& tables;
  uint8_t* pixels;  // frame row y0, column 0
  int32_t stride, y0;

  uint8_t* at(int32_t x, int32_t y) const { return pixels + (y - y0) * stride + x * kBytes; }
  void store(int32_t x, int32_t y, const fx::Rgb24& c) {
    store_pixel(tables, kFormat, c, x, y, at(x, y));
  }
  void store_row(int32_t x, int32_t y, const fx::Rgb24* c, int32_t n) {
    uint8_t* out = at(x, y);
    for (int32_t i = 0; i < n; ++i, out += kBytes)
      store_pixel(tables, kFormat, c[i], x + i, y, out);
  }
  // A rectangle of one colour (tiles no triangle reaches, and each tile's clear): the dither
  // repeats every four pixels across and down, so the 4 x 4 pattern is packed once and copied.
  void store_fill(const raster::detail::TileArea& a, const fx::Rgb24& c) {
    uint8_t pattern[4][4][kBytes];
    for (int32_t j = 0; j < 4; ++j)
      for (int32_t i = 0; i < 4; ++i) store_pixel(tables, kFormat, c, i, j, pattern[j][i]);
    for (int32_t y = a.y0; y < a.y1; ++y) {
      uint8_t* out = at(a.x0, y);
      for (int32_t x = a.x0; x < a.x1; ++x, out += kBytes)
        for (int32_t k = 0; k < kBytes; ++k) out[k] = pattern[y & 3][x & 3][k];
    }
  }
  // Each fragment goes straight from the tile job to its pixel: tiles keep no colour buffer
  // (raster::render_tile_direct), only depth.
  bool shades_direct() const { return true; }
  void shade_direct(const RuntimeShader& shader, const raster::Fragment& f) {
    store(f.x, f.y, shader.shade(f));
  }
};

}  // namespace spectrast::runtime
