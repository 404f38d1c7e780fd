#include "spectral/color_space.h"

namespace spectrast::spectral {

Mat3 Mat3::operator*(const Mat3& o) const {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
  return r;
}

Mat3 Mat3::inverse() const {
  const auto& a = m;
  const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  const double inv = 1.0 / det;
  Mat3 r;
  r.m[0][0] = c00 * inv;
  r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv;
  r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
  r.m[1][0] = c01 * inv;
  r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv;
  r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
  r.m[2][0] = c02 * inv;
  r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv;
  r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
  return r;
}

Xyz xyz_of(Chromaticity c, double luminance) {
  return {c.x / c.y * luminance, luminance, (1 - c.x - c.y) / c.y * luminance};
}

Chromaticity chromaticity_of(const Xyz& v) {
  const double sum = v.x + v.y + v.z;
  return sum > 0 ? Chromaticity{v.x / sum, v.y / sum} : Chromaticity{0, 0};
}

Mat3 rgb_from_xyz(const RgbColorSpace& s) {
  // Columns: XYZ of each primary at unit luminance, scaled so that R = G = B = 1 is the white.
  const Xyz r = xyz_of(s.red), g = xyz_of(s.green), b = xyz_of(s.blue), w = xyz_of(s.white);
  const Mat3 primaries{{{r.x, g.x, b.x}, {r.y, g.y, b.y}, {r.z, g.z, b.z}}};
  const Xyz scale = primaries.inverse() * w;
  const Mat3 xyz_from_rgb = primaries * Mat3::diagonal(scale.x, scale.y, scale.z);
  return xyz_from_rgb.inverse();
}

Mat3 bradford(const Xyz& from, const Xyz& to) {
  constexpr Mat3 kBradford{
      {{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
  const Xyz s = kBradford * from, d = kBradford * to;
  return kBradford.inverse() * Mat3::diagonal(d.x / s.x, d.y / s.y, d.z / s.z) * kBradford;
}

}  // namespace spectrast::spectral
