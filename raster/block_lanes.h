// One sample per pixel: a triangle's three edge functions at the 16 pixel centres of a leaf block,
// as lanes (lane l is pixel (l % 4, l / 4) of the block), and the block's coverage from them.
//
// The lanes step from the block's first centre by the edge's per-pixel steps, so a block costs
// three 64-bit evaluations, not one per pixel. The lane type is int32 when every value the
// block can produce fits (lanes_fit_int32: the biased value and the biased value plus its bias,
// at the block's four corner centres, since E is linear), else int64. In int32 the steps are
// added modulo 2^32: the partial sums may wrap, but each lane's final value is in range, so it
// is exact (and no signed addition overflows).
#pragma once

#include <cstdint>
#include <type_traits>

#include "raster/limits.h"
#include "raster/setup.h"

// SIMD lanes where the target has 128-bit integer vectors; a build may turn them off
// (SPECTRAST_SIMD_LANES=0) to run the scalar paths of a Cortex-M on a host (tests/raster).
#ifndef SPECTRAST_SIMD_LANES
#if defined(__SSE2__) || defined(__ARM_NEON)
#define SPECTRAST_SIMD_LANES 1
#else
#define SPECTRAST_SIMD_LANES 0
#endif
#endif

namespace spectrast::raster {

inline constexpr int kBlockLanes = kBlockPx * kBlockPx;

// Every biased value and every unbiased value (biased + bias) of the three edges at the pixel
// centres of [x0, x1) x [y0, y1) fits int32: then so do the lanes of every block inside it.
inline bool lanes_fit_int32(const TriangleSetup& t, int32_t x0, int32_t y0, int32_t x1,
                            int32_t y1) {
  const SampleRect r = sample_rect(x0, y0, x1, y1, 0);
  for (int k = 0; k < 3; ++k) {
    if (edge_min(t, k, r) < INT32_MIN || edge_max(t, k, r) + t.bias[k] > INT32_MAX) return false;
  }
  return true;
}

// Lanes in [x0, x1) x [y0, y1) of the block at (bx, by), the rectangle clipped to the block.
inline uint32_t lanes_in_rect(int32_t bx, int32_t by, int32_t x0, int32_t y0, int32_t x1,
                              int32_t y1) {
  const int32_t i0 = x0 > bx ? x0 - bx : 0, i1 = x1 < bx + kBlockPx ? x1 - bx : kBlockPx;
  const int32_t j0 = y0 > by ? y0 - by : 0, j1 = y1 < by + kBlockPx ? y1 - by : kBlockPx;
  if (i0 >= i1 || j0 >= j1) return 0;
  const uint32_t row = ((1u << i1) - 1) & ~((1u << i0) - 1);
  uint32_t lanes = 0;
  for (int32_t j = j0; j < j1; ++j) lanes |= row << (j * kBlockPx);
  return lanes;
}

// Edge k at the block's first pixel centre and its steps one pixel right and down, modulo 2^N
// (Wrap: uint32_t or uint64_t); every lane is origin + i step_x + j step_y.
template <class Wrap>
struct LaneSteps {
  Wrap origin, step_x, step_y;
};
template <class Int>
LaneSteps<std::make_unsigned_t<Int>> lane_steps(const TriangleSetup& t, int k, int32_t bx,
                                                int32_t by) {
  using Wrap = std::make_unsigned_t<Int>;
  const int32_t sx = bx * kSubpixelOne + kSubpixelHalf;  // < 2^20 (sample_rect)
  const int32_t sy = by * kSubpixelOne + kSubpixelHalf;
  return {static_cast<Wrap>(static_cast<Int>(t.c[k] + int64_t{t.a[k]} * sx + int64_t{t.b[k]} * sy)),
          static_cast<Wrap>(t.a[k]) * kSubpixelOne, static_cast<Wrap>(t.b[k]) * kSubpixelOne};
}

// A block's lanes one at a time, and only the lanes asked for: the definition, and the path of
// targets without SIMD. A small triangle's rectangle is a few lanes of its block, so a Cortex-M
// steps through those rows and columns only, and a covered lane's values are computed again from
// the block's origin when asked for instead of being stored. Int = int32_t only when
// lanes_fit_int32 holds for the block.
template <class Int>
class ScalarBlockLanes {
 public:
  using Wrap = std::make_unsigned_t<Int>;

  // The lanes of `wanted` where all three biased values are >= 0: the pixels of the block at
  // (bx, by) that the triangle covers (top-left rule included).
  uint32_t cover(const TriangleSetup& t, int32_t bx, int32_t by, uint32_t wanted) {
    for (int k = 0; k < 3; ++k) steps_[k] = lane_steps<Int>(t, k, bx, by);
    constexpr uint32_t kRow = (1u << kBlockPx) - 1;
    uint32_t covered = 0;
    for (int j = 0; j < kBlockPx; ++j) {
      const uint32_t row = (wanted >> (j * kBlockPx)) & kRow;
      if (row == 0) continue;
      const int i0 = __builtin_ctz(row), i1 = 32 - __builtin_clz(row);
      Wrap e[3];
      for (int k = 0; k < 3; ++k) e[k] = value(k, i0, j);
      for (int i = i0; i < i1; ++i) {
        if (static_cast<Int>(e[0] | e[1] | e[2]) >= 0) covered |= 1u << (j * kBlockPx + i);
        for (int k = 0; k < 3; ++k) e[k] += steps_[k].step_x;
      }
    }
    return covered & wanted;
  }

  // The biased value of edge k at lane l, any lane of the block cover() was last asked about.
  Int edge(int k, int l) const { return static_cast<Int>(value(k, l % kBlockPx, l / kBlockPx)); }

 private:
  Wrap value(int k, int i, int j) const {
    return steps_[k].origin + steps_[k].step_x * static_cast<Wrap>(i) +
           steps_[k].step_y * static_cast<Wrap>(j);
  }
  LaneSteps<Wrap> steps_[3];
};

#if SPECTRAST_SIMD_LANES
// The same for int32 lanes, a block row (4 lanes) per 128-bit vector (GCC/Clang vector types):
// each edge's row is the row above plus its y step, and a row's coverage is four sign bits.
// Vectors of uint32 wrap like the scalar path's; the result is the same, bit for bit (tested).
using LaneRow = uint32_t __attribute__((vector_size(16)));
using LaneRowBits = float __attribute__((vector_size(16)));  // the same bits, for movmskps

inline uint32_t row_coverage(LaneRow any_negative) {  // bit i set where lane i's sign bit is clear
#if defined(__SSE2__)
  return ~static_cast<uint32_t>(
             __builtin_ia32_movmskps(reinterpret_cast<LaneRowBits>(any_negative))) &
         0xfu;
#else
  const LaneRow weight = {1, 2, 4, 8};
  const LaneRow bits = (~any_negative >> 31) * weight;
  return bits[0] | bits[1] | bits[2] | bits[3];
#endif
}

// int32 lanes with every lane of the block computed at once and kept for edge().
class SimdBlockLanes {
 public:
  uint32_t cover(const TriangleSetup& t, int32_t bx, int32_t by, uint32_t wanted) {
    static_assert(kBlockPx == 4, "one 4-lane vector per block row");
    LaneRow any[kBlockPx] = {};
    for (int k = 0; k < 3; ++k) {
      const LaneSteps<uint32_t> e = lane_steps<int32_t>(t, k, bx, by);
      LaneRow row = LaneRow{0, e.step_x, 2 * e.step_x, 3 * e.step_x} + e.origin;
      for (int j = 0; j < kBlockPx; ++j, row += e.step_y) {
        __builtin_memcpy(&e_[k][j * kBlockPx], &row, sizeof row);
        any[j] |= row;
      }
    }
    uint32_t covered = 0;
    for (int j = 0; j < kBlockPx; ++j) covered |= row_coverage(any[j]) << (j * kBlockPx);
    return covered & wanted;
  }
  int32_t edge(int k, int l) const { return e_[k][l]; }

 private:
  int32_t e_[3][kBlockLanes];
};
#endif

// The lanes a target computes fastest: SimdBlockLanes for int32 where there is SIMD, else
// ScalarBlockLanes. Either gives the same coverage and values (tested).
template <class Int>
struct FastestBlockLanes {
  using type = ScalarBlockLanes<Int>;
};
#if SPECTRAST_SIMD_LANES
template <>
struct FastestBlockLanes<int32_t> {
  using type = SimdBlockLanes;
};
#endif
inline constexpr bool kSimdBlockLanes = SPECTRAST_SIMD_LANES;
template <class Int>
using BlockLanes = typename FastestBlockLanes<Int>::type;

// Perspective-correct barycentrics of the setup's triangle from the unbiased edge values e at a
// sample: w_k = (E_k / w_k) / sum_j (E_j / w_j), with the vertices' 1/w in the setup.
template <class Setup>  // with the vertices' inv_w
inline void perspective_weights(const Setup& t, const float e[3], float w[3]) {
  for (int k = 0; k < 3; ++k) w[k] = e[k] * t.inv_w[k];
  const float inv_sum = 1.0f / (w[0] + w[1] + w[2]);
  for (int k = 0; k < 3; ++k) w[k] *= inv_sum;
}

}  // namespace spectrast::raster
