// Four single-precision lanes as one value (GCC and Clang vector types: SSE2 on x86-64, NEON on
// aarch64 and armhf, scalar code elsewhere), and the few operations the block kernels need
// beyond +, -, *, / and comparisons, with a scalar overload of each so that one formula serves a
// lane and a point (bake_block.h). Every operation is IEEE single precision lane by lane, so a
// lane gets the same bits as the scalar formula on every architecture.
#pragma once

#include <cstdint>
#include <cstring>

namespace spectrast::spectral::lanes {

inline constexpr int kWidth = 4;
using Floats = float __attribute__((vector_size(16)));
// What comparing lanes gives, 0 or -1 per lane: a vector of int, which is not int32_t's type
// where int32_t is long (arm-none-eabi).
using Ints = decltype(Floats{} < Floats{});
using Bits = uint32_t __attribute__((vector_size(16)));

// The representation of each lane, and back.
inline uint32_t bits_of(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline Bits bits_of(Floats v) {
  return reinterpret_cast<Bits>(v);
}
inline float float_of(uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
inline Floats float_of(Bits b) {
  return reinterpret_cast<Floats>(b);
}

inline int32_t as_signed(uint32_t v) {
  return int32_t(v);
}
inline Ints as_signed(Bits v) {
  return reinterpret_cast<Ints>(v);
}
inline uint32_t as_unsigned(int32_t v) {
  return uint32_t(v);
}
inline Bits as_unsigned(Ints v) {
  return reinterpret_cast<Bits>(v);
}

// v in every lane of F (float or Floats).
template <class F>
inline F broadcast(float v) {
  return F{} + v;
}

// Conversions as C's: int to float rounded to nearest, float to int truncated towards zero.
inline float to_float(int32_t i) {
  return float(i);
}
inline Floats to_float(Ints i) {
  return __builtin_convertvector(i, Floats);
}
inline int32_t truncate(float v) {
  return int32_t(v);
}
inline Ints truncate(Floats v) {
  return __builtin_convertvector(v, Ints);
}

// c ? a : b, lane by lane (c from a comparison).
template <class T>
inline T select(bool c, T a, T b) {
  return c ? a : b;
}
inline Floats select(Ints c, Floats a, Floats b) {
  return c ? a : b;
}
inline Ints select(Ints c, Ints a, Ints b) {
  return c ? a : b;
}

// Correctly rounded square root (one SQRTPS or FSQRT on the SIMD targets).
inline float sqrt(float v) {
  return __builtin_sqrtf(v);
}
inline Floats sqrt(Floats v) {
  Floats r;
  for (int l = 0; l < kWidth; ++l) r[l] = __builtin_sqrtf(v[l]);
  return r;
}

// Lanes [first, first + 4) of a, those at or past count as 0 (the block's last, partial quad).
inline Floats load(const float* a, int first, int count) {
  Floats v;
  if (first + kWidth <= count) {
    std::memcpy(&v, a + first, sizeof v);
    return v;
  }
  for (int l = 0; l < kWidth; ++l) v[l] = first + l < count ? a[first + l] : 0.0f;
  return v;
}
inline void store(Floats v, float* a, int first) {
  std::memcpy(a + first, &v, sizeof v);
}

}  // namespace spectrast::spectral::lanes
