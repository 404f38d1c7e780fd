// From a covered sample's edge values to what the tile job (tile_renderer.h) needs of it: the
// values as float, the sample's depth, and the Fragment a shader receives (perspective-correct
// barycentrics, mapped through the clip polygon when the triangle is a piece of one).
#pragma once

#include <cstdint>

#include "raster/block_lanes.h"
#include "raster/rasterizer.h"

namespace spectrast::raster::detail {

// An edge value as float, the same correctly rounded conversion either way: from int32 when it
// fits, because 32-bit cores convert int32 in one FPU instruction and int64 in a library call of
// dozens (at a covered sample 0 <= e <= twice the area, which fits for all but huge triangles).
inline float edge_to_float(int32_t e) {
  return static_cast<float>(e);
}
inline float edge_to_float(int64_t e) {
  if constexpr (sizeof(void*) < 8) {
    if (e >= INT32_MIN && e <= INT32_MAX) return static_cast<float>(static_cast<int32_t>(e));
  }
  return static_cast<float>(e);
}
inline void edges_to_float(const int64_t e[3], float out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = edge_to_float(e[k]);
}

// What a covered pixel of one triangle needs of its setup, copied out once per rectangle into
// locals the shading call cannot change, so they may stay in registers across it.
struct PixelConstants {
  int32_t bias[3];
  float z0, dz_de1, dz_de2;
  float inv_w[3];
  uint32_t prim;
  int32_t clip_poly;
  explicit PixelConstants(const TriangleSetup& t)
      : bias{t.bias[0], t.bias[1], t.bias[2]},
        z0(t.z0),
        dz_de1(t.dz_de1),
        dz_de2(t.dz_de2),
        inv_w{t.inv_w[0], t.inv_w[1], t.inv_w[2]},
        prim(t.prim),
        clip_poly(t.clip_poly) {}
};

// Window depth from e1, e2: the unbiased values of edges 1 and 2 at the sample, as float.
template <class Setup>  // TriangleSetup or PixelConstants
inline float depth_at(const Setup& t, float e1, float e2) {
  return t.z0 + e1 * t.dz_de1 + e2 * t.dz_de2;
}

// The fragment of triangle t (set up by `part`) at perspective-correct barycentrics w of t, which
// are those of its clip polygon's fan triangle when it is one.
inline Fragment fragment_at(const Rasterizer& part, const TriangleSetup& t, int32_t x, int32_t y,
                            const float w[3], float depth, int sample) {
  Fragment f;
  f.x = x;
  f.y = y;
  f.prim = t.prim;
  f.depth = depth;
  f.sample = static_cast<uint8_t>(sample);
  if (t.clip_poly < 0) {
    for (int k = 0; k < 3; ++k) f.bary[k] = w[k];
  } else {
    const ClipPolygon& poly = part.clip_polygon(t.clip_poly);
    for (int i = 0; i < 3; ++i) {
      f.bary[i] = w[0] * poly.bary[t.fan[0]][i] + w[1] * poly.bary[t.fan[1]][i] +
                  w[2] * poly.bary[t.fan[2]][i];
    }
  }
  return f;
}

// The same from the unbiased edge values e at the sample.
inline Fragment fragment_from_edges(const Rasterizer& part, const TriangleSetup& t, int32_t x,
                                    int32_t y, const float e[3], float depth, int sample) {
  float w[3];
  perspective_weights(t, e, w);
  return fragment_at(part, t, x, y, w, depth, sample);
}
inline Fragment fragment_from_edges(const Rasterizer& part, const TriangleSetup& t, int32_t x,
                                    int32_t y, const int64_t e[3], float depth, int sample) {
  float f[3];
  edges_to_float(e, f);
  return fragment_from_edges(part, t, x, y, f, depth, sample);
}

}  // namespace spectrast::raster::detail
