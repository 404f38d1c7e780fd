// RGB to a reflectance spectrum: Jakob and Hanika 2019, "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling" (Computer Graphics Forum 38(2)). A colour's spectrum is a sigmoid
// of a quadratic in wavelength,
//   s(lambda) = S(c0 t^2 + c1 t + c2),  S(x) = 1/2 + x / (2 sqrt(1 + x^2)),
//   t = (lambda - 360 nm) / 470 nm,
// smooth, in (0, 1) everywhere (a reflectance by construction), and three numbers. The
// coefficients of a colour space's colours are tabulated by the project's optimiser at build time
// (tools/gen_rgb_uplift.cpp: Gauss-Newton in CIELAB under the space's white, the paper's
// parameterisation) and interpolated here, as pbrt-v4's RGBToSpectrumTable does.
//
// Freestanding: the table is data, the lookup arithmetic.
#pragma once

#include <cstdint>

namespace spectrast::spectral {

inline constexpr double kUpliftLoNm = 360, kUpliftHiNm = 830;

struct SigmoidPolynomial {
  double c0 = 0, c1 = 0, c2 = 0;  // of t = (nm - 360) / 470

  double at(double nm) const {
    const double t = (nm - kUpliftLoNm) / (kUpliftHiNm - kUpliftLoNm);
    const double x = (c0 * t + c1) * t + c2;
    if (x > 1e150) return 1;  // the sigmoid's limits, where x^2 would overflow
    if (x < -1e150) return 0;
    return 0.5 + x / (2 * __builtin_sqrt(1 + x * x));
  }
};

// The table's resolution: kUpliftResolution brightness nodes (the largest channel's value, at
// smoothstep(smoothstep(k / (N - 1))), denser near black and white) times a square of the two
// other channels' ratios to it, for each choice of the largest channel.
inline constexpr int kUpliftResolution = 32;

struct UpliftTable {
  float scale[kUpliftResolution];
  // [largest channel][brightness][next channel's ratio][the one after's][c0, c1, c2]
  float coeff[3][kUpliftResolution][kUpliftResolution][kUpliftResolution][3];
};

// The brightness node k: smoothstep(smoothstep(k / (N - 1))).
double uplift_scale(int k);

// The spectrum of linear RGB (r, g, b), each clamped to [0, 1], from a colour space's table.
SigmoidPolynomial uplift(const UpliftTable& table, double r, double g, double b);

}  // namespace spectrast::spectral
