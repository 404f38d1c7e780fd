// A pixel's position and normal from its triangle's three packed vertices (asset_format.h's
// PackedVertex: six int16 values in three 32-bit words) at its Q2.30 weights, for the kernels of
// kernel_select.cpp. Each term is the high 32 bits of a 32 x 16-bit product, which a core with the
// DSP extension (Cortex-M4, M7) does in one SMLAWB or SMLAWT that also picks the half of the
// word and adds; other cores and the host compute the same bits in 64-bit arithmetic.
//
//   value                          | format          | range and error
//   -------------------------------+-----------------+-----------------------------------------
//   weight w_k                     | Q2.30           | a pixel's barycentrics: sum |w_k| <= 1
//                                  |                 | and a rounding
//   vertex value v_k               | int16           | grid position q, or the normal x 32767
//   term floor(w_k v_k / 2^16)     | v's unit x 2^14 | |term| < 2^29: no int32 overflow; floored,
//                                  |                 | so up to one 2^-14 unit below
//   sum of the three terms >> 14   | v's unit        | floor(sum w_k v_k / 2^30) or one below
//                                  |                 | it (the three floors lose under 3 units
//                                  |                 | of 2^-14): a step of the vertex grid, or
//                                  |                 | 3e-5 of a unit normal
//
// Positions come out as the grid's Q16.16 and normals at the vertices' scale, as
// spectral/fixed/mcu_kernels.h's McuInput takes them.
#pragma once

#include <cstdint>

#include "runtime/asset_format.h"
#include "spectral/fixed/mcu_vector.h"
#include "spectral/fixed/vector.h"

#if defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#endif

namespace spectrast::runtime {

namespace detail {

inline uint32_t packed_word(const PackedVertex* v, int i) {
  uint32_t u;
  __builtin_memcpy(&u, reinterpret_cast<const uint8_t*>(v) + 4 * i, sizeof u);
  return u;
}

// acc + floor(w h / 2^16) for the low (kHigh false) or high 16-bit half h of a word.
template <bool kHigh>
inline int32_t add_weighted_half(int32_t acc, int32_t w, uint32_t word) {
#if defined(__ARM_FEATURE_DSP)
  return kHigh ? __smlawt(w, int32_t(word), acc) : __smlawb(w, int32_t(word), acc);
#else
  // The half moved to the top of the word (exact: h 2^16 fits int32), so the term is the high
  // word of one 32 x 32-bit product: floor(w h 2^16 / 2^32), SMLAWB's bits.
  const int32_t top = int32_t(kHigh ? word & 0xffff0000u : word << 16);
  return acc + int32_t((int64_t{w} * top) >> 32);
#endif
}

template <bool kHigh>
inline int32_t mix_half(const int32_t w[3], const PackedVertex* const corner[3], int word) {
  int32_t acc = 0;
  for (int k = 0; k < 3; ++k)
    acc = add_weighted_half<kHigh>(acc, w[k], packed_word(corner[k], word));
  return acc >> 14;
}

}  // namespace detail

// Words: 0 = position x | y << 16, 1 = position z | normal x << 16, 2 = normal y | z << 16, as
// PackedVertex lies in a pack (little-endian, asset_format.h) on a little-endian core.
inline void interpolate_packed(const int32_t w[3], const PackedVertex* const corner[3],
                               spectral::fixed::Vec3i* position, spectral::fixed::Vec3i* normal) {
  using detail::mix_half;
  *position = {mix_half<false>(w, corner, 0), mix_half<true>(w, corner, 0),
               mix_half<false>(w, corner, 1)};
  *normal = {mix_half<true>(w, corner, 1), mix_half<false>(w, corner, 2),
             mix_half<true>(w, corner, 2)};
}

// An interpolated packed normal n (interpolate_packed's, at a pixel's weights: each |n_i| <=
// 2^15) made unit, in Q2.30, as spectral/fixed/mcu_vector.h's normalize_mcu does but knowing its
// scale: |n|^2 fits 32 bits, so it is the rsqrt's argument as it is (or times 4) without the
// generic search for the top bit and the 64-bit square sum.
//
//   value          | format                   | range and error
//   ---------------+--------------------------+----------------------------------------------
//   n_i            | the vertices' int16 scale | |n_i| <= 2^15: n_i 2^16 fits int32
//   nn = |n|^2     | uint32                   | <= 3 2^30; taken here when >= 2^28 (|n| at
//                  |                          | least half a unit: vertex normals that nearly
//                  |                          | cancel take normalize_mcu, as does zero)
//   s              | Q0.32                    | nn, or 4 nn below 2^30: in [2^30, 2^32), so
//                  |                          | rsqrt_mcu(s) = 2^30 / sqrt(s / 2^32) in (1, 2]
//   unit_i         | Q2.30                    | n_i 2^16 y / 2^32 (times 2 for 4 nn): n_i /
//                  |                          | |n| within normalize_mcu's 6 steps
//
// Weights outside their triangle (not the rasterizer's) would wrap in the unsigned squares,
// never overflow: a wrong unit vector, not undefined behaviour.
inline bool normalize_packed_normal(const spectral::fixed::Vec3i& n, spectral::fixed::Vec3i* unit) {
  namespace fx = spectral::fixed;
  const uint32_t x = uint32_t(n.x), y = uint32_t(n.y), z = uint32_t(n.z);
  const uint32_t nn = x * x + y * y + z * z;
  if (nn < (1u << 28)) return false;
  const bool low = nn < (1u << 30);
  int32_t r = int32_t(fx::rsqrt_mcu(low ? nn << 2 : nn));
  r ^= r >> 31;  // 2^31 (s = 2^30) as INT32_MAX, as normalize_mcu
  const int shift = low ? 1 : 0;
  const auto scaled = [r, shift](uint32_t c) {
    return int32_t(uint32_t(fx::mul_hi(int32_t(c << 16), r)) << shift);
  };
  *unit = {scaled(x), scaled(y), scaled(z)};
  return true;
}

}  // namespace spectrast::runtime
