// cos^n in fixed point for n from 1 to 1e6: (1 - d)^n = exp(-n * -ln(1 - d)), with d = 1 - cos
// given exactly (vector.h), so the result is accurate near cos = 1, monotone in n, never NaN, and
// exactly zero once it falls below the last Q2.30 step.
//
//   -ln(1 - d):  d < 2^-8: the series d + d^2/2 + d^3/3 + ...   (Q0.62, 9 terms)
//                else: 1 - d = 2^-k c with c in [1/2, 1); -ln = k ln 2 + 2 atanh(u),
//                      u = (1 - c) / (1 + c) <= 1/3             (Q0.62, exact quotient, 20 terms)
//   t = n * -ln(1 - d)                                           (Q8.56; t >= 22 gives 0)
//   exp(-t) = 2^-i * exp(-f ln 2), t / ln 2 = i + f              (Taylor, Q0.62, 20 terms)
#pragma once

#include <cstdint>

#include "spectral/fixed/q_format.h"

namespace spectrast::spectral::fixed {

inline constexpr uint64_t kLn2Q62 = 0x2C5C85FDF473DE6Bull;     // ln 2 * 2^62
inline constexpr uint64_t kInvLn2Q62 = 0x5C551D94AE0BF85Eull;  // 2^62 / ln 2

// floor(num * 2^62 / den) for num < den < 2^63, by restoring division (62 steps, exact).
inline uint64_t div_q62(uint64_t num, uint64_t den) {
  uint64_t q = 0, r = num;
  for (int i = 0; i < 62; ++i) {
    r <<= 1;  // r < den < 2^63, so 2r fits
    q <<= 1;
    if (r >= den) {
      r -= den;
      q |= 1;
    }
  }
  return q;
}

// -ln(1 - d) for d in (0, 1) given in Q0.62, result in Q8.56.
inline uint64_t neg_log1m_q56(uint64_t d) {
  if (d < (kOne62 >> 8)) {
    uint64_t power = d, sum = 0;
    for (uint32_t k = 1; k <= 9 && power != 0; ++k) {
      sum += div_small(power, k);
      power = mul_shift_u64(power, d, 62);
    }
    return sum >> 6;
  }
  uint64_t c = kOne62 - d;  // 1 - d in Q0.62, > 0
  int k = 0;
  while (c < (kOne62 >> 1)) {
    c <<= 1;
    ++k;
  }
  const uint64_t u = div_q62(kOne62 - c, kOne62 + c);  // (1 - c) / (1 + c), Q0.62
  const uint64_t u2 = mul_shift_u64(u, u, 62);
  uint64_t power = u, sum = 0;
  for (uint32_t j = 0; j < 20 && power != 0; ++j) {
    sum += div_small(power, 2 * j + 1);
    power = mul_shift_u64(power, u2, 62);
  }
  return (2 * sum >> 6) + uint64_t(k) * (kLn2Q62 >> 6);
}

// exp(-t) for t in Q8.56, result in Q2.30 rounded to nearest (0 once below half a step).
inline uint32_t exp_neg_q30(uint64_t t) {
  const uint64_t y = mul_shift_u64(t, kInvLn2Q62, 62);  // t / ln 2, Q8.56
  const uint64_t i = y >> 56;
  if (i >= 32) return 0;
  const uint64_t x = mul_shift_u64((y & (kOne56 - 1)) << 6, kLn2Q62, 62);  // f ln 2, Q0.62
  // e^-x = sum (-x)^k / k!, x < 0.7: terms fall fast; positive and negative sums kept apart.
  uint64_t term = kOne62, plus = kOne62, minus = 0;
  for (uint32_t k = 1; k <= 20 && term != 0; ++k) {
    term = div_small(mul_shift_u64(term, x, 62), k);
    (k % 2 ? minus : plus) += term;
  }
  const uint64_t r = plus - minus;  // Q0.62, in (0.5, 1]
  const int shift = 32 + int(i);
  const uint64_t rounded = (r + (uint64_t{1} << (shift - 1))) >> shift;
  return uint32_t(rounded > uint64_t(kOne30) ? kOne30 : rounded);
}

// (1 - d)^n: d = 1 - cos in Q0.62 (vector.h), n in Q24.8 (>= 1). Result in Q2.30.
inline uint32_t pow_q30(uint64_t d, uint32_t n_q8) {
  if (d == 0) return uint32_t(kOne30);
  if (d >= kOne62) return 0;
  // -ln(1 - d) > d, and the Q8.56 logarithm below never falls under floor(d / 64): when n d alone
  // reaches the underflow bound, so does n * -ln(1 - d), and the result is the same zero without
  // the logarithm. Most of a surface lies far outside its highlight and ends here.
  constexpr uint64_t kUnderflow = uint64_t{22} << 56;
  const U128 lower = mul_full(d >> 6, n_q8);
  if ((lower.hi >> 8) != 0 || ((lower.hi << 56) | (lower.lo >> 8)) >= kUnderflow) return 0;
  const uint64_t ln = neg_log1m_q56(d);  // Q8.56, < 2^62
  // t = ln * n / 256; past 22 (2^-31.7) the result rounds to zero, so test before multiplying.
  const U128 p = mul_full(ln, n_q8);
  if ((p.hi >> 8) != 0) return 0;
  const uint64_t t = (p.hi << 56) | (p.lo >> 8);
  if (t >= kUnderflow) return 0;
  return exp_neg_q30(t);
}

}  // namespace spectrast::spectral::fixed
