// The fixed-point number formats of the FPU-less shading path, and the integer helpers they need.
// Every operation here is plain integer arithmetic with defined results, so the same inputs give
// the same bits on every architecture.
//
//   format  | storage | range                  | resolution | holds
//   --------+---------+------------------------+------------+----------------------------------
//   Q2.30   | int32   | [-2, 2)                | 9.3e-10    | unit-vector components, cosines,
//           |         |                        |            | cos^n, reflectances (<= 2)
//   Q16.16  | int32   | [-32768, 32768)        | 1.5e-5     | world positions (shading inputs)
//   Q8.24   | int32   | [-128, 128)            | 6.0e-8     | linear RGB output and the colour
//           |         |                        |            | coefficients; saturates, never wraps
//   Q24.8   | uint32  | [0, 16 777 216)        | 3.9e-3     | shininess n (1 to 1e6)
//   Q0.62   | uint64  | [0, 4)                 | 2.2e-19    | 1 - cos, inside the power function
//   Q8.56   | uint64  | [0, 256)               | 1.4e-17    | -ln(cos) and n * -ln(cos)
#pragma once

#include <cstdint>

namespace spectrast::spectral::fixed {

inline constexpr int32_t kOne30 = int32_t{1} << 30;
inline constexpr int32_t kOne24 = int32_t{1} << 24;
inline constexpr int32_t kOne16 = int32_t{1} << 16;
inline constexpr uint64_t kOne62 = uint64_t{1} << 62;
inline constexpr uint64_t kOne56 = uint64_t{1} << 56;

inline int32_t saturate_i32(int64_t v) {
  return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<int32_t>(v));
}

// v clamped to [-1, 1] in Q2.30: cosines and unit-vector components, which rounding may step
// just past it.
inline int32_t clamp_unit_q30(int64_t v) {
  return int32_t(v > kOne30 ? kOne30 : (v < -kOne30 ? -kOne30 : v));
}

// |v| clamped at 2^62: the accumulators' saturation bound, so two of them still add in int64.
inline constexpr int64_t kAccumulatorLimit = int64_t{1} << 62;
inline int64_t saturate_acc(int64_t v) {
  return v > kAccumulatorLimit ? kAccumulatorLimit
                               : (v < -kAccumulatorLimit ? -kAccumulatorLimit : v);
}

// The full 128-bit product of two uint64, as high and low words: one instruction where the
// compiler has a 128-bit type (x86-64, aarch64), else from 32-bit halves. Both are exact, so
// the bits are the same either way.
struct U128 {
  uint64_t hi, lo;
};
inline U128 mul_full(uint64_t a, uint64_t b) {
#ifdef __SIZEOF_INT128__
  const unsigned __int128 p = static_cast<unsigned __int128>(a) * b;
  return {static_cast<uint64_t>(p >> 64), static_cast<uint64_t>(p)};
#else
  const uint64_t al = a & 0xffffffffu, ah = a >> 32, bl = b & 0xffffffffu, bh = b >> 32;
  const uint64_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
  const uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  return {hh + (lh >> 32) + (hl >> 32) + (mid >> 32), (mid << 32) | (ll & 0xffffffffu)};
#endif
}
// (a * b) >> shift, 0 < shift < 64, assuming the result fits 64 bits.
inline uint64_t mul_shift_u64(uint64_t a, uint64_t b, int shift) {
  const U128 p = mul_full(a, b);
  return (p.hi << (64 - shift)) | (p.lo >> shift);
}

// (a * b) >> shift (truncated towards zero) for any int64 a and int32 b, 0 < shift < 64,
// saturated at 2^62.
inline int64_t mul_shift_sat(int64_t a, int32_t b, int shift) {
  if (a == 0 || b == 0) return 0;
  const uint64_t ua = a < 0 ? 0 - uint64_t(a) : uint64_t(a);
  const uint64_t ub = b < 0 ? 0 - uint64_t(int64_t{b}) : uint64_t(b);
  const bool negative = (a < 0) != (b < 0);
  const U128 p = mul_full(ua, ub);
  uint64_t r =
      (p.hi >> shift) != 0 ? uint64_t(kAccumulatorLimit) : (p.hi << (64 - shift)) | (p.lo >> shift);
  if (r > uint64_t(kAccumulatorLimit)) r = uint64_t(kAccumulatorLimit);
  return negative ? -int64_t(r) : int64_t(r);
}

// Exact division by a reciprocal: floor(a / d) for any a and any d >= 2, given
// recip = floor((2^64 - 1) / d). Then a * recip / 2^64 lies in (a / d - 1, a / d], so the high
// word of the product is the quotient or one less, and one remainder test settles it. A 64-bit
// division is a library call of a hundred instructions or more on 32-bit cores; this is a 64x64
// multiply, a multiply and a compare, with the same result bit for bit.
inline uint64_t reciprocal_of(uint64_t d) {
  return ~uint64_t{0} / d;
}
inline uint64_t div_by_reciprocal(uint64_t a, uint64_t d, uint64_t recip) {
  uint64_t q = mul_full(a, recip).hi;
  if (a - q * d >= d) ++q;
  return q;
}

// floor(a / k) for the small constant divisors of the power series (k = 2 .. kMaxSmallDivisor),
// from a table of reciprocals made at compile time.
inline constexpr uint32_t kMaxSmallDivisor = 64;
struct SmallReciprocals {
  uint64_t r[kMaxSmallDivisor + 1];
  constexpr SmallReciprocals() : r() {
    for (uint32_t k = 2; k <= kMaxSmallDivisor; ++k) r[k] = ~uint64_t{0} / k;
  }
};
inline constexpr SmallReciprocals kSmallReciprocals{};
inline uint64_t div_small(uint64_t a, uint32_t k) {
  return k == 1 ? a : div_by_reciprocal(a, k, kSmallReciprocals.r[k]);
}

// floor(sqrt(v)), bit by bit.
inline constexpr uint64_t isqrt64(uint64_t v) {
  uint64_t result = 0, bit = uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= result + bit) {
      v -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return result;
}

inline constexpr int bit_length(uint64_t v) {
  return v == 0 ? 0 : 64 - __builtin_clzll(v);
}

// Host-side conversion of a real to a format with `frac_bits`, rounded and saturated.
inline int32_t to_fixed(double v, int frac_bits) {
  const double scaled = v * double(int64_t{1} << frac_bits);
  if (!(scaled == scaled)) return 0;
  if (scaled >= 2147483647.0) return INT32_MAX;
  if (scaled <= -2147483648.0) return INT32_MIN;
  return int32_t(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
}
inline double from_fixed(int64_t v, int frac_bits) {
  return double(v) / double(int64_t{1} << frac_bits);
}

}  // namespace spectrast::spectral::fixed
