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
    const auto vec = [](const int32_t* v) { return fx::Vec3i{v[0], v[1], v[2]}; };
    const fx::McuInput in =
        fx::mcu_input(fx::interpolate_mcu(w, vec(a.position), vec(b.position), vec(c.position)),
                      fx::interpolate_mcu(w, vec(a.normal), vec(b.normal), vec(c.normal)), s.eye);
    return s.kernel(in, s.material, *s.power, s.lights);
  }
  void shade_to(const raster::Fragment& f, Color* out) const { *out = shade(f); }
  Color resolve(const Color* s, int n) const {  // one sample a pixel: n is 1
    return n == 1 ? s[0] : Color{s[0].r, s[0].g, s[0].b};
  }
};

struct StripTarget {
  const DisplayTables& tables;
  PixelFormat format;
  uint8_t* pixels;  // frame row y0, column 0
  int32_t stride, y0;

  uint8_t* at(int32_t x, int32_t y) const {
    return pixels + (y - y0) * stride + x * bytes_per_pixel(format);
  }
  void store(int32_t x, int32_t y, const fx::Rgb24& c) {
    store_pixel(tables, format, c, x, y, at(x, y));
  }
  void store_row(int32_t x, int32_t y, const fx::Rgb24* c, int32_t n) {
    uint8_t* out = at(x, y);
    const int32_t step = bytes_per_pixel(format);
    for (int32_t i = 0; i < n; ++i, out += step) store_pixel(tables, format, c[i], x + i, y, out);
  }
  void store_fill(const raster::detail::TileArea& a, const fx::Rgb24& c) {
    for (int32_t y = a.y0; y < a.y1; ++y)
      for (int32_t x = a.x0; x < a.x1; ++x) store(x, y, c);
  }
  // RGB565 panels take each fragment straight from the tile job: no tile colour buffer.
  bool shades_direct() const {
    return format == PixelFormat::kRgb565 || format == PixelFormat::kRgb565Swapped;
  }
  void shade_direct(const RuntimeShader& shader, const raster::Fragment& f) {
    store(f.x, f.y, shader.shade(f));
  }
};

}  // namespace spectrast::runtime
