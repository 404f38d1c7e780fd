// A strip as the rasterizer draws into it (raster::Rasterizer::begin_immediate): its pixels (a
// strip buffer, or the framebuffer's rows), their depth, and the meshlet whose triangles are being
// handed over. Each triangle is drawn at once (raster/immediate_triangle.h) and each covered pixel
// that passes the depth test is shaded in the microcontroller tier, in its instance's object
// space, and stored in the strip's format.
#pragma once

#include <cstdint>

#include "raster/immediate_triangle.h"
#include "raster/rasterizer.h"
#include "runtime/display_pack.h"
#include "runtime/instance_state.h"
#include "spectral/fixed/interpolate.h"

namespace spectrast::runtime {

struct StripCanvas {
  const DisplayTables* tables;
  uint8_t* pixels;  // frame row y0, column 0
  int32_t stride, y0;
  raster::DepthWindow depth;  // the strip's rows, all columns
  // The meshlet being submitted (Renderer::submit_meshlet sets them before each submit).
  const Renderer::InstanceState* instance;
  Kernel kernel;  // the instance's, or its lobe-free one (lobe_bound.h); null: black
  // The sinks' draws: a triangle shaded (draw_to_canvas), or black where the lobe-free kernel
  // is (no diffuse term: draw_black_to_canvas).
  raster::TriangleSink shaded, black;
  const uint8_t* triangles;  // its byte indices
  const uint32_t* to_mesh;   // its vertices' indices in the mesh
};

// Rows [y0, y1) of the canvas, every column, in colour c: the dither repeats every four pixels
// across and down, so the 4 x 4 pattern is packed once and copied.
template <PixelFormat kFormat>
void fill_rows(const StripCanvas& canvas, int32_t width, int32_t y0, int32_t y1,
               const spectral::fixed::Rgb24& c) {
  constexpr int32_t kBytes = bytes_per_pixel(kFormat);
  uint8_t pattern[4][4][kBytes];
  for (int32_t j = 0; j < 4; ++j)
    for (int32_t i = 0; i < 4; ++i) store_pixel(*canvas.tables, kFormat, c, i, j, pattern[j][i]);
  for (int32_t y = y0; y < y1; ++y) {
    uint8_t* out = canvas.pixels + (y - canvas.y0) * canvas.stride;
    int32_t x = 0;
    if constexpr (kBytes != 3) {  // four pixels, 8 or 16 bytes, as 32-bit words
      uint32_t words[kBytes];
      __builtin_memcpy(words, pattern[y & 3], sizeof words);
      for (; x + 4 <= width; x += 4, out += 4 * kBytes) __builtin_memcpy(out, words, sizeof words);
    }
    for (; x < width; ++x, out += kBytes)
      for (int32_t k = 0; k < kBytes; ++k) out[k] = pattern[y & 3][x & 3][k];
  }
}

// A piece of a clipped triangle: weights w in the piece to those in the whole triangle, as the
// tile renderer maps them (raster/tile_fragment.h's fragment_at), in float.
inline void weights_in_whole(const raster::ClipPolygon& poly, const uint8_t fan[3],
                             const float w[3], float whole[3]) {
  for (int i = 0; i < 3; ++i)
    whole[i] =
        w[0] * poly.bary[fan[0]][i] + w[1] * poly.bary[fan[1]][i] + w[2] * poly.bary[fan[2]][i];
}

// The kernels' Q2.30 weights of a pixel from its plane's (raster/immediate_triangle.h): the float
// plane's truncated (bary_q30_inside), after the clip map for a piece, so they are the tile
// renderer's bits; the integer plane's as they are, or through the same map for a piece.
inline void kernel_weights(const float w[3], const raster::ClipPolygon* poly, const uint8_t fan[3],
                           int32_t q[3]) {
  namespace fx = spectral::fixed;
  if (poly == nullptr) return fx::bary_q30_inside(w, q);
  float whole[3];
  weights_in_whole(*poly, fan, w, whole);
  fx::bary_q30_inside(whole, q);
}
inline void kernel_weights(const int32_t w[3], const raster::ClipPolygon* poly,
                           const uint8_t fan[3], int32_t q[3]) {
  if (poly == nullptr) {
    for (int k = 0; k < 3; ++k) q[k] = w[k];
    return;
  }
  const float piece[3] = {float(w[0]) * 0x1p-30f, float(w[1]) * 0x1p-30f, float(w[2]) * 0x1p-30f};
  kernel_weights(piece, poly, fan, q);
}

// raster::TriangleSink::draw for a canvas (user): triangle prim & 127 of the canvas's meshlet,
// its packed vertices found at its first shaded pixel, interpolated and shaded per pixel by the
// instance's kernel.
template <PixelFormat kFormat, class Plane>
raster::SetupResult draw_to_canvas(void* user, const raster::SnappedVertex v[3], int64_t area2,
                                   uint32_t prim, const raster::ClipPolygon* poly,
                                   const uint8_t fan[3]) {
  const StripCanvas& canvas = *static_cast<const StripCanvas*>(user);
  const Renderer::InstanceState& s = *canvas.instance;
  // The triangle's packed vertices (positions as Q16.16 of the grid space, normals at their
  // 16-bit scale: asset_format.h's PackedVertex), found at the first pixel shaded (most
  // micro-triangles cover no pixel centre, or lose every depth test) and read in place.
  const PackedVertex* corner[3] = {nullptr, nullptr, nullptr};
  return raster::draw_immediate<Plane>(
      v, area2, canvas.depth, [&](int32_t x, int32_t y, const typename Plane::Weight w[3]) {
        if (corner[0] == nullptr) {
          const uint8_t* t = canvas.triangles + 3 * (prim & 127u);
          for (int k = 0; k < 3; ++k) corner[k] = &s.mesh.vertices[canvas.to_mesh[t[k]]];
        }
        int32_t q[3];
        kernel_weights(w, poly, fan, q);
        uint8_t* out =
            canvas.pixels + (y - canvas.y0) * canvas.stride + x * bytes_per_pixel(kFormat);
        store_pixel(*canvas.tables, kFormat, canvas.kernel(s, corner, q), x, y, out);
      });
}

// The same where the meshlet's lobe-free kernel is black (lobe_bound.h: no diffuse term, the
// lobe 0 at every pixel): each pixel that passes its depth test stored black, what the kernel
// would give, without its weights, vertices or call.
template <PixelFormat kFormat, class Plane>
raster::SetupResult draw_black_to_canvas(void* user, const raster::SnappedVertex v[3],
                                         int64_t area2, uint32_t, const raster::ClipPolygon*,
                                         const uint8_t[3]) {
  const StripCanvas& canvas = *static_cast<const StripCanvas*>(user);
  return raster::draw_immediate<Plane>(
      v, area2, canvas.depth, [&](int32_t x, int32_t y, const typename Plane::Weight*) {
        uint8_t* out =
            canvas.pixels + (y - canvas.y0) * canvas.stride + x * bytes_per_pixel(kFormat);
        store_pixel(*canvas.tables, kFormat, spectral::fixed::Rgb24{0, 0, 0}, x, y, out);
      });
}

}  // namespace spectrast::runtime
