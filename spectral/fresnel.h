// Unpolarised Fresnel reflectance of a smooth interface, light arriving from vacuum (or air,
// n = 1) at incidence cos_i = cos(phi_in) in [0, 1]. Born & Wolf, Principles of Optics, 1.5.2;
// for absorbing media with the complex index eta + i kappa, the same equations in complex form
// (Born & Wolf 14.2; as in pbrt-v4 FrComplex).
#pragma once

#include "spectral/math.h"

namespace spectrast::spectral {

struct Complex {
  double re, im;
};
inline Complex operator+(Complex a, Complex b) {
  return {a.re + b.re, a.im + b.im};
}
inline Complex operator-(Complex a, Complex b) {
  return {a.re - b.re, a.im - b.im};
}
inline Complex operator*(Complex a, Complex b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
inline Complex operator/(Complex a, Complex b) {
  const double d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
inline double norm(Complex a) {
  return a.re * a.re + a.im * a.im;
}
// Principal square root (non-negative real part), without cancellation.
inline Complex sqrt_c(Complex z) {
  const double m = sqrt_d(sqrt_d(norm(z)) * 0.5 + abs_d(z.re) * 0.5);
  if (m == 0) return {0, 0};
  if (z.re >= 0) return {m, z.im / (2 * m)};
  return {abs_d(z.im) / (2 * m), z.im < 0 ? -m : m};
}

inline double clamp_cos(double c) {
  return c < 0 ? 0 : (c > 1 ? 1 : c);
}

// Reflectance for s- and p-polarised light at a dielectric of relative index eta (> 0).
struct Polarised {
  double s, p;
};
inline Polarised fresnel_dielectric_sp(double cos_i, double eta) {
  cos_i = clamp_cos(cos_i);
  const double sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return {1, 1};  // total internal reflection (eta < 1 only)
  const double cos_t = sqrt_d(1 - sin2_t);
  const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return {rs * rs, rp * rp};
}

inline double fresnel_dielectric(double cos_i, double eta) {
  const Polarised r = fresnel_dielectric_sp(cos_i, eta);
  return 0.5 * (r.s + r.p);
}

inline double fresnel_conductor(double cos_i, double eta, double kappa) {
  cos_i = clamp_cos(cos_i);
  const Complex n{eta, kappa};
  const Complex ci{cos_i, 0};
  const Complex sin2_t = Complex{1 - cos_i * cos_i, 0} / (n * n);
  const Complex cos_t = sqrt_c(Complex{1, 0} - sin2_t);
  const Complex r_parl = (n * ci - cos_t) / (n * ci + cos_t);
  const Complex r_perp = (ci - n * cos_t) / (ci + n * cos_t);
  return 0.5 * (norm(r_parl) + norm(r_perp));
}

// Schlick 1994: F0 + (1 - F0) (1 - cos)^5.
inline double fresnel_schlick(double cos_i, double f0) {
  const double m = 1 - clamp_cos(cos_i);
  const double m2 = m * m;
  return f0 + (1 - f0) * m2 * m2 * m;
}

}  // namespace spectrast::spectral
