// The colour arithmetic of the microcontroller tier (mcu_kernels.h), as sum_lights' Ops (McuSum):
// the fast tier's (FastSum) in 32 bits. A lit light's diffuse and specular factors are Q2.30 values
// in [0, 1]; times a Q8.24 coefficient that is the high word of one 32 x 32-bit multiply, and
// the sum over terms and lights is a 32-bit saturating add, where sum_lights carries 64-bit
// products and accumulators (on a Cortex-M, two registers each, and the spills that follow).
//
//   value                     | format | range and error
//   --------------------------+--------+------------------------------------------------------
//   factor f (cos, cos^n)     | Q2.30  | clamped to [0, 2^30 - 1]: 1 is one step short, so 2 f
//                             |        | fits int32
//   coefficient c             | Q8.24  | any int32 (display RGB may be negative)
//   f c                       | Q8.24  | 2 floor(2 f c / 2^32): within 2 steps (1.2e-7) below
//                             |        | f c / 2^30, and |f c| < |c|, so it fits
//   Fresnel table at cos      | Q8.24  | node j and the fraction t in Q0.23 from cos >> 7
//                             |        | (Q2.23): a + 2 floor((b - a) 2^8 t / 2^32), within 2
//                             |        | steps of the exact lerp at t; when b - a does not fit
//                             |        | int32 (entries past +-64 of opposite signs, which only
//                             |        | a dimmer far above 1 makes), the same lerp in int64
//   sum                       | Q8.24  | saturating at the int32 ends
//
// A light whose attenuation is not 1 (a point light) scales its factors past [0, 1]: those
// terms are the fast tier's (64-bit, saturated to int32) before they join the 32-bit sum; its
// Fresnel table is looked up as above.
#pragma once

#include <cstdint>

#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/mcu_vector.h"

namespace spectrast::spectral::fixed {

inline constexpr int32_t kMcuFactorMax = kOne30 - 1;

inline int32_t unit_factor(int32_t q30) {
  return q30 < 0 ? 0 : (q30 > kMcuFactorMax ? kMcuFactorMax : q30);
}

// f c for a unit factor f (Q2.30, unit_factor's range) and a Q8.24 coefficient, in Q8.24.
inline int32_t scale_by_factor(int32_t f, int32_t c) {
  return int32_t(uint32_t(mul_hi(int32_t(uint32_t(f) << 1), c)) << 1);
}

// a + b, held at the int32 ends when it would pass them.
inline int32_t add_saturating(int32_t a, int32_t b) {
  int32_t s;
  if (__builtin_add_overflow(a, b, &s)) return b > 0 ? INT32_MAX : INT32_MIN;
  return s;
}

// Where a unit factor falls in the baked Fresnel table: node j and the fraction in Q0.23.
struct McuTableStep {
  int32_t j, t;
};
inline McuTableStep mcu_table_step(int32_t cos_unit) {
  const int32_t u = (cos_unit >> 7) * (kBakedTableSize - 1);  // Q2.23 times 127: below 2^30
  return {u >> 23, u & ((1 << 23) - 1)};                      // j <= 126 as cos < 1
}
inline int32_t mcu_table_at(const BakedPair& p, const McuTableStep& s, int c) {
  const int32_t a = p.table[s.j][c], b = p.table[s.j + 1][c];
  int32_t d;
  if (__builtin_sub_overflow(b, a, &d)) {
    return saturate_i32(a + 2 * ((int64_t{b} - a) * (int64_t{s.t} << 8) >> 32));
  }
  // Within 2 steps below the exact lerp, so past INT32_MIN only for entries within 2 of it.
  return add_saturating(a, int32_t(uint32_t(mul_hi(d, s.t << 8)) << 1));
}

// sum_lights' Ops for the microcontroller tier (the table above): a light of attenuation 1 gives
// unit factors, scaled in 32 bits; another (a point light) the fast tier's Q8.24 factors, whose
// 64-bit products are saturated to int32 before they join the sum. LightSet::kDirectional folds
// the choice away.
struct McuSum {
  using Acc = int32_t;
  struct Factor {
    int32_t value;  // Q2.30 in unit_factor's range when unit, else Q8.24
    bool unit;
  };
  struct Factors {
    Factor diffuse, specular;
  };
  static Factors factors(const FixedTerms& t, int32_t atten) {
    if (atten == kOne24) return {{unit_factor(t.cos_in), true}, {unit_factor(t.specular), true}};
    return {{attenuate_q24(t.cos_in, atten), false}, {attenuate_q24(t.specular, atten), false}};
  }
  static bool dark(const Factors& f) { return f.specular.value == 0; }
  static void add(Acc& acc, const Factor& f, int32_t coefficient) {
    acc = add_saturating(acc, f.unit ? scale_by_factor(f.value, coefficient)
                                     : saturate_i32(mul_q24(f.value, coefficient)));
  }
  using Step = McuTableStep;
  static Step table_step(int32_t cos_in) { return mcu_table_step(unit_factor(cos_in)); }
  static int32_t table_at(const BakedPair& p, const Step& s, int c) {
    return mcu_table_at(p, s, c);
  }
  static int32_t finish(Acc acc) { return acc; }
};

}  // namespace spectrast::spectral::fixed
