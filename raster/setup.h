// Triangle setup: from three snapped vertices to the integer edge functions, fill-rule biases,
// bounding box and interpolation constants that the tile traversal reads.
#pragma once

#include <cstdint>

#include "raster/limits.h"

namespace spectrast::raster {

// A vertex after the viewport transform and snapping.
struct SnappedVertex {
  int32_t x, y;  // window position in 1/256 pixel (|x|, |y| <= kMaxCoordSub + 2 * 256)
  float z;       // window depth in [0, 1]
  float inv_w;   // 1 / clip w (1 for window-space input): weights perspective-correct barycentrics
};

// Edge k is the edge opposite vertex k, oriented so that the inside of the triangle is where
// E_k >= 0. Then the screen-space barycentric of vertex k is E_k / area2 (unbiased E_k).
//   E_k(s) = a[k] * s.x + b[k] * s.y + c[k] - bias[k]       s in subpixels
// bias[k] is 1 for edges that are neither top nor left (y-down window coordinates), so a sample
// exactly on such an edge fails the test E >= 0: the top-left fill rule, in integers.
struct TriangleSetup {
  int32_t a[3], b[3];          // |a|, |b| <= kMaxEdgeDelta = 2^22
  int64_t c[3];                // biased constants; |c| <= 2^45 (limits.h)
  int64_t area2;               // twice the area in subpixel^2, > 0
  int32_t bias[3];             // 0 or 1
  int32_t px0, py0, px1, py1;  // pixel bounding box, half-open, inside the viewport
  float z0, dz_de1, dz_de2;    // depth = z0 + E1 * dz_de1 + E2 * dz_de2 (screen-linear)
  float inv_w[3];
  uint32_t prim;
  int32_t clip_poly;  // -1: bary are the triangle's own; else polygon index (see Rasterizer)
  uint8_t fan[3];     // the polygon points this triangle spans, when clip_poly >= 0
  // One byte for both flags, so the struct stays 120 bytes (the arena holds thousands of them).
  bool fits_int32 : 1;   // partial blocks may step in int32 (limits.h, "32-bit steps")
  bool lanes_int32 : 1;  // every edge value at the pixel centres of any block-aligned rectangle
                         // inside the box fits int32, biased or not (one-sample lanes and rows)
};

// The samples of a pixel rectangle [px0, px1) x [py0, py1): pixel centres widened by the reach of
// the sample pattern, in subpixels.
// Sample positions in subpixels: inside the viewport, |s| < 2^20 + reach (limits.h), so int32, and
// every product with an edge coefficient (|A|, |B| <= 2^22) is one 32 x 32 -> 64-bit multiply.
struct SampleRect {
  int32_t x_lo, x_hi, y_lo, y_hi;
};

inline SampleRect sample_rect(int32_t px0, int32_t py0, int32_t px1, int32_t py1, int32_t reach) {
  return {
      px0 * kSubpixelOne + kSubpixelHalf - reach, (px1 - 1) * kSubpixelOne + kSubpixelHalf + reach,
      py0 * kSubpixelOne + kSubpixelHalf - reach, (py1 - 1) * kSubpixelOne + kSubpixelHalf + reach};
}

// Largest and smallest biased edge value over a sample rectangle (E is linear: a corner).
inline int64_t edge_max(const TriangleSetup& t, int k, const SampleRect& r) {
  return t.c[k] + int64_t{t.a[k]} * (t.a[k] > 0 ? r.x_hi : r.x_lo) +
         int64_t{t.b[k]} * (t.b[k] > 0 ? r.y_hi : r.y_lo);
}
inline int64_t edge_min(const TriangleSetup& t, int k, const SampleRect& r) {
  return t.c[k] + int64_t{t.a[k]} * (t.a[k] > 0 ? r.x_lo : r.x_hi) +
         int64_t{t.b[k]} * (t.b[k] > 0 ? r.y_lo : r.y_hi);
}

// kDropped is never returned by setup_triangle: the Rasterizer uses it for a full arena.
enum class SetupResult : uint8_t { kOk, kDegenerate, kCulled, kOutside, kDropped };

struct SetupState {
  // Right and bottom end of the pixels set up: the viewport's size, or a tile window's end
  // (Rasterizer::begin_frame), whose left and top end the rasterizer applies after setup.
  int32_t width, height;
  int32_t sample_reach;     // largest sample offset from a pixel centre, in subpixels
  int8_t keep_orientation;  // +1 keep only clockwise-on-screen, -1 only counter-clockwise, 0 both
};

// The extent of three snapped vertices, in subpixels.
struct SubpixelBox {
  int32_t xmin, xmax, ymin, ymax;
  int32_t extent() const {  // the larger side
    return xmax - xmin > ymax - ymin ? xmax - xmin : ymax - ymin;
  }
};
inline SubpixelBox vertex_box(const SnappedVertex v[3]) {
  SubpixelBox b{v[0].x, v[0].x, v[0].y, v[0].y};
  for (int i = 1; i < 3; ++i) {
    b.xmin = v[i].x < b.xmin ? v[i].x : b.xmin;
    b.xmax = v[i].x > b.xmax ? v[i].x : b.xmax;
    b.ymin = v[i].y < b.ymin ? v[i].y : b.ymin;
    b.ymax = v[i].y > b.ymax ? v[i].y : b.ymax;
  }
  return b;
}

// The pixels [px0, px1) x [py0, py1) whose samples (pixel i's in [i 256 + 128 - reach,
// i 256 + 128 + reach]) a box can hold, not yet clipped to any viewport: the first at or right of
// its low end, the last at or left of its high end (>> floors for either sign; coordinates are at
// most 2^21 + 2^9 in magnitude, limits.h, so these sums stay far inside int32).
struct PixelBox {
  int32_t px0, py0, px1, py1;
};
inline PixelBox pixel_box(const SubpixelBox& b, int32_t reach) {
  return {-((-(b.xmin - kSubpixelHalf - reach)) >> kSubpixelBits),
          -((-(b.ymin - kSubpixelHalf - reach)) >> kSubpixelBits),
          ((b.xmax - kSubpixelHalf + reach) >> kSubpixelBits) + 1,
          ((b.ymax - kSubpixelHalf + reach) >> kSubpixelBits) + 1};
}

// Edge k of a triangle, opposite vertex k, from = v[k + 1] to to = v[k + 2], oriented (times the
// sign of the area) so that the inside is where a (s.x - from.x) + b (s.y - from.y) - bias >= 0.
// bias is 1 unless the edge is top or left: y down, a left edge runs upwards (dy < 0), a top edge
// is horizontal and runs right, so top or left when the first nonzero of (a, b) is positive
// (|a|, |b| < 2^23: no overflow).
struct EdgeCoefficients {
  int32_t a, b, bias;
};
inline EdgeCoefficients edge_coefficients(const SnappedVertex& from, const SnappedVertex& to,
                                          int32_t orientation) {
  const int32_t a = -(to.y - from.y) * orientation;
  const int32_t b = (to.x - from.x) * orientation;
  const int32_t lead = a != 0 ? a : b;
  return {a, b, static_cast<int32_t>(static_cast<uint32_t>(lead - 1) >> 31)};
}

// Twice the signed area of a snapped triangle: > 0 when it runs clockwise on the y-down screen.
// The differences of two guard-band coordinates fit int32 (|d| <= 2^22 + 2^10, limits.h), their
// products int64: 32 x 32 -> 64-bit multiplies, as a 32-bit core has them.
inline int64_t signed_area2(const SnappedVertex& a, const SnappedVertex& b,
                            const SnappedVertex& c) {
  const int32_t ex1 = b.x - a.x, ey1 = b.y - a.y;
  const int32_t ex2 = c.x - a.x, ey2 = c.y - a.y;
  return int64_t{ex1} * ey2 - int64_t{ey1} * ex2;
}

// What setup_triangle decides from the area alone: kDegenerate, kCulled, or kOk (set it up).
inline SetupResult orientation_result(int64_t area2, const SetupState& state) {
  if (area2 == 0) return SetupResult::kDegenerate;
  const int32_t orientation = area2 > 0 ? 1 : -1;
  return state.keep_orientation != 0 && orientation != state.keep_orientation ? SetupResult::kCulled
                                                                              : SetupResult::kOk;
}

// area2 is signed_area2(v[0], v[1], v[2]), which the caller has (its cull test) and need not
// compute again.
SetupResult setup_triangle(const SnappedVertex v[3], int64_t area2, const SetupState& state,
                           TriangleSetup* out);
inline SetupResult setup_triangle(const SnappedVertex v[3], const SetupState& state,
                                  TriangleSetup* out) {
  return setup_triangle(v, signed_area2(v[0], v[1], v[2]), state, out);
}

}  // namespace spectrast::raster
