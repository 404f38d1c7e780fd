// cos^n from a per-material table, for the fast fixed-point tier: kPowerIntervals equal steps of
// the cosine over [lo, 1], linearly interpolated, where lo^n = 2^-24 (below it the term is under
// the output's last Q8.24 step and is 0). The table is made before the frame (make_power_table,
// on the host or at firmware build time); evaluating it is a subtraction, two multiplies and a
// lookup in 32-bit arithmetic.
//
// Error. Near cos = 1, cos^n ~ exp(-t) with t = n (1 - cos); the table spans t in [0, 24 ln 2]
// for any n, so its step is h = 16.6 / kPowerIntervals in t, and linear interpolation of exp(-t)
// errs by at most h^2 / 8 = 3.3e-5 (of 1, at t = 0). For small n the curve is flatter and the
// error smaller. tests/spectral/fast_kernel_test.cpp measures it from n = 1 to 1e6.
//
//   value     | format          | range
//   ----------+-----------------+--------------------------------------------------
//   cos, lo   | Q2.30           | [0, 1]
//   position  | Q16.16          | (cos - lo) * scale >> shift, in [0, kPowerIntervals]
//   value[i]  | Q2.30           | (lo + i (1 - lo) / kPowerIntervals)^n, in [2^-24, 1]
#pragma once

#include <cstdint>

namespace spectrast::spectral::fixed {

inline constexpr int kPowerIntervals = 1024;

struct PowerTable {
  int32_t lo = 0;      // Q2.30: cos <= lo gives 0
  uint32_t scale = 0;  // with shift: (cos - lo) * scale >> shift is the Q16.16 position
  int32_t shift = 0;
  int32_t value[kPowerIntervals + 1] = {};
};

// cos^n for cos in Q2.30 (cosines above 1 are clamped upstream).
inline int32_t power_of(const PowerTable& t, int32_t cos) {
  if (cos <= t.lo) return 0;
  // cos - lo < 2^30 and scale < 2^32: the product stays below 2^62.
  const uint32_t p = uint32_t((uint64_t(uint32_t(cos - t.lo)) * t.scale) >> t.shift);
  uint32_t j = p >> 16, f = p & 0xFFFFu;
  if (j >= uint32_t(kPowerIntervals)) j = kPowerIntervals - 1, f = 0x10000u;  // cos = 1
  const int32_t a = t.value[j], b = t.value[j + 1];
  return a + int32_t((int64_t{b - a} * int32_t(f)) >> 16);
}

// The table for shininess n (Q24.8, as the kernels carry it), with libm's pow in double.
void make_power_table(uint32_t shininess_q8, PowerTable* out);

}  // namespace spectrast::spectral::fixed
