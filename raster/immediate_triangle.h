// One triangle drawn at once into a window of pixels that has its own depth buffer: no setup
// record, no bins, no tiles. The firmware component's strips (runtime/strip_draw.h) draw each
// triangle this way as the vertex pass hands it over, so a strip needs only its pixels and their
// depth, whatever its triangle count.
//
// The same pixels and values as setup_triangle and the tile job's one-sample path (setup.cpp,
// tile_renderer.h) give a triangle: the top-left fill rule from the same integer edge functions,
// E_k = a_k (s.x - from.x) + b_k (s.y - from.y) - bias_k at pixel centres, so the same pixels
// are covered. Their depth and perspective-correct weights come from a plane policy: FloatPlane,
// the tile renderer's float arithmetic (its depths and barycentrics bit for bit, for cores with
// an FPU), or ImmediatePlane, integers (immediate_plane.h: within 2^-23 of
// those depths and 2^-15 of those weights, for cores without one). Either way the depth test
// (kLess, writing) keeps the first of two triangles at one depth, as the tile renderer does.
//
//   value                                              | bound (limits.h's)           | type
//   ---------------------------------------------------+------------------------------+------
//   snapped coordinates, 1/256 px                      | |x|, |y| <= 2^21 + 2^9       | int32
//   a_k, b_k (coordinate differences)                  | |a|, |b| <= D, the box's     | int32
//                                                      | extent, and <= 2^22 + 2^10   |
//   s - from at the pixel centres walked (inside the   | |s - from| <= D + 256        | int32
//   box, rounded inwards; the steps go one pixel past  |                              |
//   it: a run's end, the next row)                     |                              |
//   E_k                                                | <= (|a| + |b|) (D + 256) + 1 | below
//                                                      | <= 2 D (D + 512) + 1         |
//
// so the walk is int32 for D < 32000 subpixels (kImmediateInt32Extent, 125 px), else int64.
// Micro-triangles (a pixel or two, the firmware's meshes) take the int32 walk: D < 2^11 and
// |a| + |b| < 2^12 give |E| < 2^24.
#pragma once

#include <cstdint>

#include "raster/block_lanes.h"
#include "raster/immediate_plane.h"
#include "raster/limits.h"
#include "raster/setup.h"
#include "raster/tile_fragment.h"

namespace spectrast::raster {

// Pixels [x0, x1) x [y0, y1) of the frame and their depth, row by row, `stride` values apart
// (the window's first pixel at depth[0]): values of the plane policy's Depth type (float for
// FloatPlane, Q4.28 int32 for ImmediatePlane), 1 at the far plane.
struct DepthWindow {
  void* depth;
  int32_t x0, y0, x1, y1, stride;
};

// setup.cpp's and the tile job's depth and weights (tile_fragment.h, block_lanes.h), in float:
// the edge values converted (from int32 where they fit), the screen-linear depth z0 + E1 dz/dE1 +
// E2 dz/dE2 and the perspective weights.
struct FloatPlane {
  using Depth = float;
  using Weight = float;
  static constexpr float kFar = 1.0f;
  struct Edges {
    float e[3];
  };
  float z0, dz_de1, dz_de2;
  float inv_w[3];

  static FloatPlane from(const SnappedVertex v[3], int64_t area) {
    const float area_f = area <= INT32_MAX ? static_cast<float>(static_cast<int32_t>(area))
                                           : static_cast<float>(area);
    const float inv_area = 1.0f / area_f;
    return {v[0].z,
            (v[1].z - v[0].z) * inv_area,
            (v[2].z - v[0].z) * inv_area,
            {v[0].inv_w, v[1].inv_w, v[2].inv_w}};
  }
  template <class Int>
  Edges edges(const Int unbiased[3]) const {
    return {{detail::edge_to_float(unbiased[0]), detail::edge_to_float(unbiased[1]),
             detail::edge_to_float(unbiased[2])}};
  }
  float depth(const Edges& e) const { return detail::depth_at(*this, e.e[1], e.e[2]); }
  void weights(const Edges& e, float w[3]) const { perspective_weights(*this, e.e, w); }
};

namespace detail {

// The rows of [px0, px1) x [py0, py1): each row of a triangle is one run of pixels, found by
// stepping to it; every covered pixel's depth tested, and shade(x, y, w) called with its
// perspective-correct weights (the plane's Weight values) when it passes (its depth already
// written).
// Inlined into the triangle's draw: left to GCC 12 it is a call per triangle with its arrays passed
// through memory (docs/performance-log.md).
template <class Int, class Plane, class Shade>
[[gnu::always_inline]] inline void walk_rows(const Int origin[3], const Int step_x[3],
                                             const Int step_y[3], const int32_t bias[3],
                                             int32_t px0, int32_t py0, int32_t px1, int32_t py1,
                                             const Plane& k, const DepthWindow& d, Shade& shade) {
  using Depth = typename Plane::Depth;
  Int row[3] = {origin[0], origin[1], origin[2]};
  Depth* depth_row = static_cast<Depth*>(d.depth) + (py0 - d.y0) * d.stride - d.x0;
  for (int32_t y = py0; y < py1; ++y, depth_row += d.stride) {
    Int e[3] = {row[0], row[1], row[2]};
    for (int i = 0; i < 3; ++i) row[i] += step_y[i];
    int32_t x = px0;
    for (; x < px1 && (e[0] | e[1] | e[2]) < 0; ++x)
      for (int i = 0; i < 3; ++i) e[i] += step_x[i];
    for (; x < px1 && (e[0] | e[1] | e[2]) >= 0; ++x) {
      Int unbiased[3];
      for (int i = 0; i < 3; ++i) unbiased[i] = e[i] + static_cast<Int>(bias[i]);
      const typename Plane::Edges values = k.edges(unbiased);
      for (int i = 0; i < 3; ++i) e[i] += step_x[i];
      const Depth z = k.depth(values);
      if (!(z < depth_row[x])) continue;
      depth_row[x] = z;
      typename Plane::Weight w[3];
      k.weights(values, w);
      shade(x, y, w);
    }
  }
}

struct WalkBox {
  int32_t px0, py0, px1, py1;
};

// The triangle's edge functions in Int at the box's first pixel centre, and its rows walked.
template <class Int, class Plane, class Shade>
[[gnu::always_inline]] inline void walk_triangle(const SnappedVertex v[3], int32_t orientation,
                                                 const WalkBox& box, const Plane& k,
                                                 const DepthWindow& d, Shade& shade) {
  Int origin[3], step_x[3], step_y[3];
  int32_t bias[3];
  const int32_t sx = box.px0 * kSubpixelOne + kSubpixelHalf;
  const int32_t sy = box.py0 * kSubpixelOne + kSubpixelHalf;
  for (int e = 0; e < 3; ++e) {
    const SnappedVertex& from = v[(e + 1) % 3];
    const EdgeCoefficients c = edge_coefficients(from, v[(e + 2) % 3], orientation);
    bias[e] = c.bias;
    origin[e] = Int{c.a} * (sx - from.x) + Int{c.b} * (sy - from.y) - c.bias;
    step_x[e] = Int{c.a} * kSubpixelOne;
    step_y[e] = Int{c.b} * kSubpixelOne;
  }
  walk_rows<Int>(origin, step_x, step_y, bias, box.px0, box.py0, box.px1, box.py1, k, d, shade);
}

}  // namespace detail

// Vertex boxes less than this wide and high (in subpixels, D) walk in int32: the budget above
// with |a| + |b| <= 2D, 2 D (D + 512) + 1 < 2^31 - 2.
inline constexpr int32_t kImmediateInt32Extent = 32000;
static_assert(2 * int64_t{kImmediateInt32Extent} * (kImmediateInt32Extent + 2 * kSubpixelOne) + 1 <
                  (int64_t{1} << 31) - 2,
              "the int32 walk's edge values fit");

// Draws triangle v (area2 = signed_area2(v), not 0; its orientation already chosen by the cull
// test) into window d: kOk when its box holds a pixel centre of the window (whether or not one is
// covered), else kOutside.
template <class Plane, class Shade>
[[gnu::always_inline]] inline SetupResult draw_immediate(const SnappedVertex v[3], int64_t area2,
                                                         const DepthWindow& d, Shade&& shade) {
  const int32_t orientation = area2 > 0 ? 1 : -1;
  const int64_t area = area2 * orientation;
  const SubpixelBox vb = vertex_box(v);
  auto [px0, py0, px1, py1] = pixel_box(vb, 0);  // pixel centres, then the window's
  px0 = px0 < d.x0 ? d.x0 : px0;
  py0 = py0 < d.y0 ? d.y0 : py0;
  px1 = px1 > d.x1 ? d.x1 : px1;
  py1 = py1 > d.y1 ? d.y1 : py1;
  if (px0 >= px1 || py0 >= py1) return SetupResult::kOutside;

  const Plane k = Plane::from(v, area);
  const detail::WalkBox box{px0, py0, px1, py1};
  const int32_t extent = vb.extent();
  if (extent < kImmediateInt32Extent) {
    detail::walk_triangle<int32_t>(v, orientation, box, k, d, shade);
  } else {
    detail::walk_triangle<int64_t>(v, orientation, box, k, d, shade);
  }
  return SetupResult::kOk;
}

}  // namespace spectrast::raster
