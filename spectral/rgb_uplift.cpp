#include "spectral/rgb_uplift.h"

namespace spectrast::spectral {
namespace {

double smoothstep(double x) {
  return x * x * (3 - 2 * x);
}

double clamp01(double v) {
  return v > 0 ? (v < 1 ? v : 1) : 0;  // NaN to 0
}

}  // namespace

double uplift_scale(int k) {
  return smoothstep(smoothstep(double(k) / (kUpliftResolution - 1)));
}

SigmoidPolynomial uplift(const UpliftTable& t, double r, double g, double b) {
  const double rgb[3] = {clamp01(r), clamp01(g), clamp01(b)};
  if (rgb[0] == rgb[1] && rgb[1] == rgb[2]) {
    // A grey is a constant spectrum: S(c2) = v (c2 infinite at 0 and 1, where at() takes the
    // sigmoid's limits).
    const double v = rgb[0];
    if (v <= 0) return {0, 0, -1e300};
    if (v >= 1) return {0, 0, 1e300};
    return {0, 0, (v - 0.5) / __builtin_sqrt(v * (1 - v))};
  }
  const int n = kUpliftResolution;
  const int m = rgb[0] > rgb[1] ? (rgb[0] > rgb[2] ? 0 : 2) : (rgb[1] > rgb[2] ? 1 : 2);
  const double z = rgb[m];  // > 0: not a grey, so not black
  const double x = rgb[(m + 1) % 3] * (n - 1) / z, y = rgb[(m + 2) % 3] * (n - 1) / z;
  int xi = int(x), yi = int(y);
  xi = xi > n - 2 ? n - 2 : xi;
  yi = yi > n - 2 ? n - 2 : yi;
  int zi = 0;  // the interval of the scale nodes holding z
  while (zi < n - 2 && t.scale[zi + 1] <= z) ++zi;
  const double dx = x - xi, dy = y - yi;
  const double dz = (z - t.scale[zi]) / (double(t.scale[zi + 1]) - t.scale[zi]);
  double c[3];
  for (int k = 0; k < 3; ++k) {
    const auto at = [&](int a, int bb, int cc) {
      return double(t.coeff[m][zi + a][yi + bb][xi + cc][k]);
    };
    const auto lerp = [](double u, double p, double q) { return p + u * (q - p); };
    c[k] =
        lerp(dz, lerp(dy, lerp(dx, at(0, 0, 0), at(0, 0, 1)), lerp(dx, at(0, 1, 0), at(0, 1, 1))),
             lerp(dy, lerp(dx, at(1, 0, 0), at(1, 0, 1)), lerp(dx, at(1, 1, 0), at(1, 1, 1))));
  }
  return {c[0], c[1], c[2]};
}

}  // namespace spectrast::spectral
