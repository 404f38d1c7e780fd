// Back-face culling of whole clusters of triangles, before their vertices are transformed or
// snapped: a cluster (a run of consecutive triangles of an index buffer) whose every triangle
// the rasterizer would certainly cull is skipped in one test, and its vertices are never
// projected unless another triangle uses them (Rasterizer::submit_clip_clusters).
//
// Certainly, because the frame must not change: a skipped triangle's snapped area must have the
// culled sign, which snapping can flip for a triangle seen nearly edge-on or a sliver. The test
// bounds it from world-space data baked once per mesh (ClusterBounds) and the frame's
// clip-from-world matrix (ClusterView), with every rounding on the way written in:
//
//   quantity                     | bound used
//   -----------------------------+------------------------------------------------------------
//   triangle normals N_t         | within the cone (axis a, half-angle theta) of the cluster
//   vertices q                   | within the sphere (centre m, radius R)
//   window area, exact           | 2A = sx sy det(A) (N_t . (q0 - e)) / (w0 w1 w2)   [1]
//                                | >= |sx sy det A| |N_t| (D - R) cos(theta + alpha + beta)
//                                |    / w_max^3, with D = |m - e|, alpha the angle from the
//                                |    axis to m - e, beta = asin(R / D)
//   window edge |X_k - X_0|      | <= G |q_k - q_0|, G = sum over x, y of
//                                |    |s| (|A_row| + rho |A_w|) / w_min, rho >= |x / w|
//   clip coordinates (float)     | |error| <= gamma_4 sum_j |M_cj q_j|: four rounded products
//   vertex position as snapped   | within r = sqrt(2) / 512 px (round to 1/256) + the float
//                                | error's effect + 1e-9 px (the rasterizer's double arithmetic)
//   snapped area                 | within 2 r (|E1| + |E2|) + 4 r^2 of the exact one
//
// [1] rows (x, y, w) of clip = M (q, 1) are A (q - e) for the eye e (where x = y = w = 0), so
// det[c0; c1; c2] = det(A) det[u0; u1; u2] = det(A) (u0 . (u1 - u0) x (u2 - u0)), u = q - e, and
// the projected area is that over w0 w1 w2 (homogeneous coordinates).
//
// The cluster is skipped only when the snapped area provably keeps the culled sign for every
// triangle, and when the sphere lies inside the viewport and the depth range, so that none of
// its triangles would have been clipped or rejected as outside: the frame and every statistic
// are the ones submit_clip gives (tests/raster/cluster_cull_test.cpp checks both).
#pragma once

#include <cstdint>

#include "raster/config.h"

namespace spectrast::raster {

// A cluster's world-space bounds, computed once per mesh (cluster_bounds), each rounded the safe
// way: the cone and sphere contain what they bound, the minima lie below the true ones.
struct ClusterBounds {
  float center[3];
  float radius;
  float axis[3];      // not necessarily unit: the test normalises it
  float cone_cos;     // <= cos(theta): every normal within theta of the axis
  float cone_sin;     // >= sin(theta)
  float min_normal;   // <= min |N_t|, N_t = (q1 - q0) x (q2 - q0) (twice the area)
  float min_fatness;  // <= min |N_t| / (|q1 - q0| + |q2 - q0|)
};

// Bounds of triangles [first, first + count) of `indices` over `positions` (x, y, z each).
// Degenerate triangles give a cluster that is never skipped.
ClusterBounds cluster_bounds(const float (*positions)[3], const uint32_t* indices, uint32_t first,
                             uint32_t count);

// What the test needs of one frame: the clip-from-world matrix M (row-major; clip = M (q, 1),
// the one that produced the ClipVertex positions, in float as they were) and the rasterizer's
// viewport and cull state. Derived once per frame.
struct ClusterView {
  double a[4][3], t[4];   // rows x, y, z, w of M: linear part and translation
  double row_norm[4];     // |a[c]|
  double w_minus_z_norm;  // |a[3] - a[2]|
  // The float rounding of clip row c at a point q of a sphere (centre m, radius R):
  // gamma_4 sum_j |M_cj q_j| <= sum_j err_abs[c][j] |m_j| + R err_radius[c] + err_const[c].
  double err_abs[4][3], err_radius[4], err_const[4];
  double eye[3];            // where x = y = w = 0
  double area_scale;        // |sx sy det A|
  double scale_x, scale_y;  // |sx|, |sy|: window pixels per unit of x / w, y / w
  int32_t away = 0;  // +1: triangles with N . (q - e) > 0 are culled; -1 the opposite; 0 none
};

ClusterView cluster_view(const float clip_from_world[4][4], const RasterConfig& config);

// True when the rasterizer would cull every triangle of the cluster (see the top of the file).
bool cluster_never_drawn(const ClusterBounds& bounds, const ClusterView& view);

}  // namespace spectrast::raster
