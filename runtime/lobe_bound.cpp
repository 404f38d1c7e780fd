#include "runtime/lobe_bound.h"

namespace spectrast::runtime {
namespace {

// Single-precision bounds without a transcendental function: a frame makes a few a meshlet, and
// a core without an FPU (Cortex-M3) would spend hundreds of instructions on each of libm's.

struct Dir {
  float v[3];
};

float dot(const float a[3], const float b[3]) {
  return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
}

// A lower bound of cos x for any x: its series to x^6, which stops after a subtracted term.
float cos_below(float x) {
  const float x2 = x * x;
  return 1.0f - x2 * (0.5f - x2 * (1.0f / 24.0f - x2 * (1.0f / 720.0f)));
}

// The unit direction from `from` to `to`, and an upper bound of the angle a sphere of radius r
// about `from` spans seen from `to` (asin s <= tan(asin s) = s / sqrt(1 - s^2), s = r / d);
// false when `to` lies within it (or nearly), which bounds nothing.
bool direction(const float from[3], const float to[3], float r, Dir* out, float* spread) {
  const float d[3] = {to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  const float len2 = dot(d, d), len = __builtin_sqrtf(len2);
  if (!(len > 1.01f * r) || !(len > 0.0f)) return false;
  for (int k = 0; k < 3; ++k) out->v[k] = d[k] / len;
  *spread = r / __builtin_sqrtf(len2 - r * r);
  return true;
}

}  // namespace

bool lobe_is_dark(const LobeView& view, const float centre[3], float radius,
                  const MeshletRecord& meshlet) {
  const float alpha = meshlet.normal_spread + kConeToleranceRad;
  if (!(alpha < kHalfPi)) return false;
  if (view.model != spectral::Model::kBlinn && view.model != spectral::Model::kPhong) return false;
  Dir v0;
  float beta;
  if (!direction(centre, view.eye, radius, &v0, &beta)) return false;
  const float* axis = meshlet.normal_axis;
  for (uint32_t l = 0; l < view.light_count; ++l) {
    const LobeView::Light& light = view.light[l];
    Dir l0{{light.v[0], light.v[1], light.v[2]}};
    float beta_l = 0.0f;
    if (light.point && !direction(centre, light.v, radius, &l0, &beta_l)) return false;
    // Facing away from the light at every pixel (N.L <= 0): no term at all, the lobe's 0 too.
    // angle(axis, L0) >= pi/2 + x for x = alpha + beta_l + margin, as axis.L0 <= -sin x, which
    // axis.L0 <= -x implies.
    if (dot(axis, l0.v) <= -(alpha + beta_l + kLobeMargin)) continue;
    // The lobe's cosine is at most cos(theta_lo) where angle(A, B) >= X (A the axis and B h0 for
    // Blinn, R0 and v0 for Phong), as A.B <= cos_below(X) implies.
    float reach;
    float ab;
    if (view.model == spectral::Model::kBlinn) {
      // cos(psi_max / 2) from below, psi_max = psi0 + delta: cos(psi0/2) cos(delta/2) -
      // sin(psi0/2) sin(delta/2) >= ch (1 - delta^2 / 8) - sh delta / 2.
      const float c0 = dot(l0.v, v0.v), delta = beta + beta_l;
      const float ch = __builtin_sqrtf(0.5f * (1.0f + c0 > 0.0f ? 1.0f + c0 : 0.0f));
      const float sh = __builtin_sqrtf(0.5f * (1.0f - c0 > 0.0f ? 1.0f - c0 : 0.0f));
      const float half_max = ch * (1.0f - 0.125f * delta * delta) - sh * 0.5f * delta;
      if (!(half_max > 0.05f)) return false;  // psi_max near pi: H turns too fast to bound
      const float h[3] = {l0.v[0] + v0.v[0], l0.v[1] + v0.v[1], l0.v[2] + v0.v[2]};
      const float h_len = 2.0f * ch;  // |L0 + v0|
      const float h0[3] = {h[0] / h_len, h[1] / h_len, h[2] / h_len};
      ab = dot(axis, h0);
      reach = alpha + delta / (2.0f * half_max);  // alpha + gamma
    } else {
      const float c = dot(axis, l0.v);
      const float r0[3] = {2 * c * axis[0] - l0.v[0], 2 * c * axis[1] - l0.v[1],
                           2 * c * axis[2] - l0.v[2]};
      ab = dot(r0, v0.v);
      reach = 2.0f * alpha + beta_l + beta;  // R turns twice as N does
    }
    if (!(ab <= cos_below(view.theta_lo + kLobeMargin + reach))) return false;
  }
  return true;
}

}  // namespace spectrast::runtime
