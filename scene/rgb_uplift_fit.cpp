#include "scene/rgb_uplift_fit.h"

#include <cmath>
#include <cstring>

namespace spectrast::scene {
namespace {

// Solves a x = b (3 x 3) by Cramer's rule; false when a is singular.
bool solve3(const double a[3][3], const double b[3], double x[3]) {
  const auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if (!(std::fabs(d) > 1e-300)) return false;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    std::memcpy(m, a, sizeof m);
    for (int r = 0; r < 3; ++r) m[r][k] = b[r];
    x[k] = det(m) / d;
  }
  return true;
}

}  // namespace

UpliftFit::UpliftFit(const spectral::Observer& o, const spectral::Spectrum& white,
                     const spectral::RgbColorSpace& space)
    : to_xyz_(spectral::rgb_from_xyz(space).inverse()) {
  double y = 0;
  for (uint32_t i = 0; i < o.xbar.count; ++i) {
    const double nm = o.xbar.nm[i], e = white.at(nm) * o.step_nm;
    nm_.push_back(nm);
    wx_.push_back(e * o.xbar.value[i]);
    wy_.push_back(e * o.ybar.value[i]);
    wz_.push_back(e * o.zbar.value[i]);
    y += wy_.back();
  }
  for (size_t i = 0; i < nm_.size(); ++i) wx_[i] /= y, wy_[i] /= y, wz_[i] /= y;
  white_ = xyz({0, 0, 1e300});
}

spectral::Xyz UpliftFit::xyz_of_rgb(const double rgb[3]) const {
  return to_xyz_ * spectral::Xyz{rgb[0], rgb[1], rgb[2]};
}

// CIELAB (CIE 15:2004) relative to the white's XYZ.
void UpliftFit::lab(const spectral::Xyz& v, double out[3]) const {
  const auto f = [](double t) {
    return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116;
  };
  const double fx = f(v.x / white_.x), fy = f(v.y / white_.y), fz = f(v.z / white_.z);
  out[0] = 116 * fy - 16, out[1] = 500 * (fx - fy), out[2] = 200 * (fy - fz);
}

double UpliftFit::fit(const double rgb[3], spectral::SigmoidPolynomial* s, int iterations) const {
  double target[3];
  lab(xyz_of_rgb(rgb), target);
  const auto residual = [&](const double q[3], double r[3]) {
    double l[3];
    lab(xyz({q[0], q[1], q[2]}), l);
    for (int k = 0; k < 3; ++k) r[k] = target[k] - l[k];
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  };
  double c[3] = {s->c0, s->c1, s->c2}, r[3];
  double left = residual(c, r);
  for (int it = 0; it < iterations && left > 1e-6; ++it) {
    double j[3][3];
    for (int k = 0; k < 3; ++k) {  // d Lab / d c_k by central differences
      const double h = 1e-4;
      double lo[3] = {c[0], c[1], c[2]}, hi[3] = {c[0], c[1], c[2]}, rl[3], rh[3];
      lo[k] -= h, hi[k] += h;
      residual(lo, rl);
      residual(hi, rh);
      for (int row = 0; row < 3; ++row) j[row][k] = (rl[row] - rh[row]) / (2 * h);
    }
    double step[3];
    if (!solve3(j, r, step)) break;
    // Bounded steps keep the sigmoid out of saturation, where the Jacobian vanishes; a step that
    // does not lower the residual is halved (at most 20 times), so the fit never gets worse.
    const double len = std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]);
    double scale = len > 50 ? 50 / len : 1;
    double next[3], rn[3], after = left;
    for (int halving = 0; halving < 20; ++halving, scale *= 0.5) {
      for (int k = 0; k < 3; ++k) next[k] = c[k] + step[k] * scale;
      after = residual(next, rn);
      if (after < left) break;
    }
    if (!(after < left)) break;  // no progress: keep the best found
    std::memcpy(c, next, sizeof c);
    std::memcpy(r, rn, sizeof r);
    left = after;
  }
  *s = {c[0], c[1], c[2]};
  return left;
}

spectral::SigmoidPolynomial uplift_refined(const spectral::UpliftTable& table, const UpliftFit& fit,
                                           double r, double g, double b) {
  spectral::SigmoidPolynomial s = spectral::uplift(table, r, g, b);
  if (s.c0 == 0 && s.c1 == 0) return s;  // a grey
  const double rgb[3] = {r < 0 ? 0 : (r > 1 ? 1 : r), g < 0 ? 0 : (g > 1 ? 1 : g),
                         b < 0 ? 0 : (b > 1 ? 1 : b)};
  fit.fit(rgb, &s);
  return s;
}

}  // namespace spectrast::scene
