// The few libm functions spectral/ needs, through compiler builtins so the layer includes no
// hosted header. They are pure functions (no OS, no errno reliance).
#pragma once

namespace spectrast::spectral {

inline double sqrt_d(double v) {
  return __builtin_sqrt(v);
}
inline double exp_d(double v) {
  return __builtin_exp(v);
}
inline double expm1_d(double v) {
  return __builtin_expm1(v);
}
inline double erf_d(double v) {
  return __builtin_erf(v);
}
inline double abs_d(double v) {
  return v < 0 ? -v : v;
}
inline bool finite_d(double v) {
  return v - v == 0;
}  // false for NaN and infinities
inline float sqrt_f(float v) {
  return __builtin_sqrtf(v);
}

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace spectrast::spectral
