#include "raster/cluster_cull.h"

#include "raster/outcode.h"

namespace spectrast::raster {
namespace {

// The float next to finite f, up or down (nextafterf without a libm call).
float next_float(float f, bool up) {
  if (f == 0) return up ? 0x1p-149f : -0x1p-149f;
  uint32_t bits;
  __builtin_memcpy(&bits, &f, sizeof bits);
  bits += (f > 0) == up ? 1 : -1u;  // the magnitude grows or shrinks by one step
  __builtin_memcpy(&f, &bits, sizeof bits);
  return f;
}
// float(v) rounded towards -inf or +inf, for finite v.
float float_down(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) > v ? next_float(f, false) : f;
}
float float_up(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) < v ? next_float(f, true) : f;
}

double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm3(const double a[3]) {
  return __builtin_sqrt(dot3(a, a));
}
double abs_d(double v) {
  return v < 0 ? -v : v;
}
void cross3(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Relative slack for the double arithmetic of the bounds and the test: each quantity goes
// through a few dozen operations of relative error 2^-53, far below this.
constexpr double kSlack = 1e-9;
// gamma_4 = 4u / (1 - 4u), u = 2^-24: the error of a float dot product of four terms, relative to
// the sum of their magnitudes (Higham, Accuracy and Stability of Numerical Algorithms, 3.1).
constexpr double kGamma4 = 4 * 0x1p-24 / (1 - 4 * 0x1p-24);
// A snapped coordinate is within half a subpixel of its window value on each axis.
constexpr double kSnapError = 1.4142135623730951 / 512 + 1e-9;

// A triangle's vertices in double, its edges from vertex 0 and their cross product N.
struct TriangleEdges {
  double q[3][3], e1[3], e2[3], n[3];
};
TriangleEdges triangle_edges(const float (*positions)[3], const uint32_t tri[3]) {
  TriangleEdges t;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) t.q[k][i] = positions[tri[k]][i];
  for (int i = 0; i < 3; ++i) {
    t.e1[i] = t.q[1][i] - t.q[0][i];
    t.e2[i] = t.q[2][i] - t.q[0][i];
  }
  cross3(t.e1, t.e2, t.n);
  return t;
}

}  // namespace

ClusterBounds cluster_bounds(const float (*positions)[3], const uint32_t* indices, uint32_t first,
                             uint32_t count) {
  ClusterBounds b{};
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, normal_sum[3] = {0, 0, 0};
  double min_normal = 0, min_fatness = 0;
  bool degenerate = count == 0;
  for (uint32_t t = 0; t < count; ++t) {
    const TriangleEdges tr = triangle_edges(positions, indices + 3 * (first + t));
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 3; ++i) {
        const double v = tr.q[k][i];
        lo[i] = (t == 0 && k == 0) || v < lo[i] ? v : lo[i];
        hi[i] = (t == 0 && k == 0) || v > hi[i] ? v : hi[i];
      }
    }
    // The cross product's rounding is below 2^-50 |e1| |e2| per component.
    const double l1 = norm3(tr.e1), l2 = norm3(tr.e2);
    const double area2 = norm3(tr.n) - 4e-15 * l1 * l2;
    // Slivers (the edges' angle below 1e-6 radians) count as degenerate: their normal's direction
    // is not known to the cone's slack below.
    if (!(area2 > 1e-6 * l1 * l2)) {
      degenerate = true;
      continue;
    }
    const double fatness = area2 / (l1 + l2);
    min_normal = t == 0 || area2 < min_normal ? area2 : min_normal;
    min_fatness = t == 0 || fatness < min_fatness ? fatness : min_fatness;
    const double inv = 1 / norm3(tr.n);
    for (int i = 0; i < 3; ++i) normal_sum[i] += tr.n[i] * inv;
  }
  double center[3];
  for (int i = 0; i < 3; ++i) {
    b.center[i] = static_cast<float>((lo[i] + hi[i]) / 2);
    center[i] = b.center[i];
  }
  const double axis_len = norm3(normal_sum);
  const bool cone = !degenerate && axis_len > 0;
  double axis[3] = {0, 0, 0};
  for (int i = 0; i < 3 && cone; ++i) {
    b.axis[i] = static_cast<float>(normal_sum[i] / axis_len);
    axis[i] = b.axis[i];
  }
  const double axis_norm = norm3(axis);  // 1 within 1e-7: the test takes it as 1 with that slack
  // The sphere's radius from the rounded centre, and the widest normal from the rounded axis.
  double radius = 0, cos_min = 1;
  for (uint32_t t = 0; t < count; ++t) {
    const TriangleEdges tr = triangle_edges(positions, indices + 3 * (first + t));
    for (int k = 0; k < 3; ++k) {
      const double d[3] = {tr.q[k][0] - center[0], tr.q[k][1] - center[1], tr.q[k][2] - center[2]};
      const double r = norm3(d);
      radius = r > radius ? r : radius;
    }
    if (!cone) continue;
    const double c = dot3(tr.n, axis) / (norm3(tr.n) * axis_norm);
    cos_min = c < cos_min ? c : cos_min;
  }
  b.radius = float_up(radius * (1 + kSlack) + 1e-30);
  if (!cone) return b;  // cone_cos 0: never skipped
  // The normals' directions are known to within 4e-15 / (|N| / |e1| |e2|) <= 4e-9 radians.
  const double cos_theta = cos_min - 1e-7;
  if (!(cos_theta > 0)) return b;
  b.cone_cos = float_down(cos_theta);
  b.cone_sin = float_up(__builtin_sqrt(1 - cos_theta * cos_theta) + 1e-7);
  b.min_normal = float_down(min_normal * (1 - kSlack));
  b.min_fatness = float_down(min_fatness * (1 - kSlack));
  return b;
}

ClusterView cluster_view(const float m[4][4], const RasterConfig& config) {
  ClusterView v{};
  for (int c = 0; c < 4; ++c) {
    for (int j = 0; j < 3; ++j) v.a[c][j] = m[c][j];
    v.t[c] = m[c][3];
    v.row_norm[c] = norm3(v.a[c]);
    v.err_radius[c] = 0;
    for (int j = 0; j < 3; ++j) {
      v.err_abs[c][j] = kGamma4 * abs_d(m[c][j]);
      v.err_radius[c] += v.err_abs[c][j];
    }
    v.err_const[c] = kGamma4 * abs_d(m[c][3]);
  }
  const double wz[3] = {v.a[3][0] - v.a[2][0], v.a[3][1] - v.a[2][1], v.a[3][2] - v.a[2][2]};
  v.w_minus_z_norm = norm3(wz);
  // A = rows x, y, w. The eye solves A e = -t (Cramer's rule, by the cofactors).
  const double* r[3] = {v.a[0], v.a[1], v.a[3]};
  double cof[3][3];
  cross3(r[1], r[2], cof[0]);
  cross3(r[2], r[0], cof[1]);
  cross3(r[0], r[1], cof[2]);
  const double det = dot3(r[0], cof[0]);
  const double rhs[3] = {-v.t[0], -v.t[1], -v.t[3]};
  if (!(abs_d(det) > 0)) return v;  // away = 0: nothing is skipped
  for (int i = 0; i < 3; ++i)
    v.eye[i] = (rhs[0] * cof[0][i] + rhs[1] * cof[1][i] + rhs[2] * cof[2][i]) / det;
  // submit_clip's viewport: window x = (W / 2)(x / w + 1), y = (H / 2)(1 - y / w).
  const double sx = config.width / 2.0, sy = -config.height / 2.0;
  v.scale_x = sx;
  v.scale_y = -sy;
  v.area_scale = abs_d(sx * sy * det);
  // The rasterizer keeps the window orientation `keep` (setup.h); a triangle has the window sign
  // of sx sy det(A) (N . (q0 - e)), so the culled ones have N . (q0 - e) of sign -keep times that.
  const int32_t keep = kept_orientation(config);
  v.away = -keep * (sx * sy * det > 0 ? 1 : -1);
  return v;
}

bool cluster_never_drawn(const ClusterBounds& b, const ClusterView& v) {
  if (v.away == 0 || !(b.cone_cos > 0) || !(b.min_fatness > 0)) return false;
  const double m[3] = {b.center[0], b.center[1], b.center[2]};
  const double radius = b.radius;
  // The angle alpha from the cone's axis (turned away from the eye) to the sphere's direction
  // d, first by its sign and then as cos alpha > sin theta (squared, |axis| = 1 within 1e-7):
  // the clusters that face the eye, about half, end here without a root or a division.
  const double d[3] = {m[0] - v.eye[0], m[1] - v.eye[1], m[2] - v.eye[2]};
  const double ad = v.away * (b.axis[0] * d[0] + b.axis[1] * d[1] + b.axis[2] * d[2]);
  if (!(ad > 0)) return false;
  const double dist2 = dot3(d, d);
  if (!(ad * ad > double(b.cone_sin) * b.cone_sin * dist2 * (1 + 1e-6))) return false;
  if (!(dist2 > double(radius) * radius)) return false;
  double at[4], err[4];  // the rows at the centre, and the float error bound of each clip row
  for (int c = 0; c < 4; ++c) {
    at[c] = dot3(v.a[c], m) + v.t[c];
    err[c] = v.err_abs[c][0] * abs_d(m[0]) + v.err_abs[c][1] * abs_d(m[1]) +
             v.err_abs[c][2] * abs_d(m[2]) + radius * v.err_radius[c] + v.err_const[c];
  }
  // Inside the depth range with room for the float error, so no vertex needs clipping.
  const double w_min = at[3] - radius * v.row_norm[3], w_max = at[3] + radius * v.row_norm[3];
  if (!(w_min > kMinW + err[3])) return false;
  if (!(at[2] - radius * v.row_norm[2] > err[2])) return false;
  if (!(at[3] - at[2] - radius * v.w_minus_z_norm > err[2] + err[3])) return false;
  // Inside the viewport (|x / w|, |y / w| < 1 after the float error), so none is outside.
  const double w_low = w_min - err[3];
  double rho[2], window_error = kSnapError;
  for (int c = 0; c < 2; ++c) {
    rho[c] = (abs_d(at[c]) + radius * v.row_norm[c]) / w_min;
    const double drift = (err[c] + rho[c] * err[3]) / w_low;  // of x / w from the float error
    if (!(rho[c] + drift < 1 - 1e-6)) return false;
    window_error += (c == 0 ? v.scale_x : v.scale_y) * drift;
  }
  // With the sphere's half-angle beta, every q0 - e is within theta + alpha + beta of every
  // culling-side normal. Bounds: cos below, sin above, each step.
  const double dist = __builtin_sqrt(dist2);
  const double cos_alpha = ad / dist * (1 - 2e-7) - kSlack;
  const double sin_alpha = __builtin_sqrt(1 - cos_alpha * cos_alpha) + kSlack;
  // (cone_cos is within 1.7e-7 of cos theta: the 1e-7 taken off, a float step, the normals'
  // error.)
  const double cos_ta = b.cone_cos * cos_alpha - b.cone_sin * sin_alpha;
  const double sin_ta = b.cone_sin * (cos_alpha + 3e-7) + (b.cone_cos + 3e-7) * sin_alpha;
  if (!(cos_ta > 0)) return false;
  const double sin_beta = radius / dist + kSlack;
  const double cos_beta = __builtin_sqrt(1 - sin_beta * sin_beta);
  const double cos_gamma = cos_ta * cos_beta - sin_ta * sin_beta - kSlack;
  if (!(cos_gamma > 0)) return false;
  // |2A| >= k |N_t| and |E1| + |E2| <= g (|e1| + |e2|) <= g |N_t| / fatness; the snapped area
  // keeps the culled sign when |N_t| (k - 2 r g / fatness) > 4 r^2.
  const double k =
      v.area_scale * (dist - radius) * cos_gamma / (w_max * w_max * w_max) * (1 - kSlack);
  const double g = (v.scale_x * (v.row_norm[0] + rho[0] * v.row_norm[3]) +
                    v.scale_y * (v.row_norm[1] + rho[1] * v.row_norm[3])) /
                   w_min * (1 + kSlack);
  const double r = window_error;
  const double margin = k - 2 * r * g / b.min_fatness;
  return margin > 0 && b.min_normal * margin > 4 * r * r * (1 + kSlack);
}

}  // namespace spectrast::raster
