// Sutherland-Hodgman clipping of one triangle in homogeneous space, in double precision so that
// no finite float input can overflow the plane distances.
#pragma once

#include <cstdint>

namespace spectrast::raster {

// A point of the clipped polygon: homogeneous position and its barycentrics in the input triangle.
struct ClipPoint {
  double pos[4];
  double bary[3];
};

// Keeps the half-space dot(coef, pos) + bias >= 0.
struct ClipPlane {
  double coef[4];
  double bias;
};

inline constexpr int kMaxClipPlanes = 7;
inline constexpr int kMaxClipPoints = 3 + kMaxClipPlanes;  // each plane adds at most one point
inline constexpr int kMaxClipTriangles = kMaxClipPoints - 2;

// Clips the triangle `in` against the planes whose bit is set in `plane_mask` and writes the
// convex polygon to `out`. Returns its point count: 0 when nothing is left, else 3 or more.
// An intersection is always interpolated from the inside point towards the outside one, so two
// triangles sharing an edge produce the same clipped points on it and stay watertight.
int clip_triangle(const ClipPoint in[3], const ClipPlane* planes, uint32_t plane_mask,
                  ClipPoint out[kMaxClipPoints]);

}  // namespace spectrast::raster
