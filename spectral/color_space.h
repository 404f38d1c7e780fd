// Colour spaces by their primaries and white point: the XYZ -> RGB matrix is derived (SMPTE RP
// 177-1993 section 3.3), never typed in. Bradford chromatic adaptation (Lam 1985; the matrix of
// ICC.1 Annex E / CIE 159) maps a scene white to the display white.
#pragma once

#include "spectral/observer.h"

namespace spectrast::spectral {

struct Chromaticity {
  double x, y;
};

struct Mat3 {
  double m[3][3];
  Xyz operator*(const Xyz& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Mat3 operator*(const Mat3& o) const;
  Mat3 inverse() const;
  static Mat3 diagonal(double a, double b, double c) { return {{{a, 0, 0}, {0, b, 0}, {0, 0, c}}}; }
};

struct RgbColorSpace {
  const char* name;
  Chromaticity red, green, blue, white;
};

// ITU-R BT.709 / IEC 61966-2-1 (sRGB), D65.
inline constexpr RgbColorSpace kSrgb{
    "sRGB", {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.3127, 0.3290}};
// ITU-R BT.2020, D65.
inline constexpr RgbColorSpace kRec2020{
    "Rec.2020", {0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}, {0.3127, 0.3290}};
// Display P3 (DCI-P3 primaries, D65 white).
inline constexpr RgbColorSpace kDisplayP3{
    "Display P3", {0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}, {0.3127, 0.3290}};

Xyz xyz_of(Chromaticity c, double luminance = 1.0);
Chromaticity chromaticity_of(const Xyz& v);

// Linear RGB (white = 1, 1, 1) from XYZ (white Y = 1).
Mat3 rgb_from_xyz(const RgbColorSpace& space);
// Bradford: XYZ under white `from` to the corresponding colour under white `to`.
Mat3 bradford(const Xyz& from, const Xyz& to);

// IEC 61966-2-1 transfer function, linear [0, 1] -> encoded [0, 1].
inline double srgb_encode(double linear) {
  if (linear <= 0) return 0;
  if (linear >= 1) return 1;
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * __builtin_pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace spectrast::spectral
