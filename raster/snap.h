// Snapping window coordinates to the subpixel grid, and the float checks the integer stage needs.
#pragma once

#include <cstdint>

#include "raster/limits.h"

namespace spectrast::raster {

inline bool is_finite(float v) {
  uint32_t bits;
  __builtin_memcpy(&bits, &v, sizeof bits);
  return (bits & 0x7f800000u) != 0x7f800000u;
}

// Rounds v * 2^kSubpixelBits to the nearest integer, ties to even (as IEEE rounding does), with v
// clamped first to the guard band plus two pixels of margin so the result always fits
// (limits.h). The scaling by a power of two, floor and the subtraction are exact in float, so the
// result is the same on every architecture. (Window coordinates are computed in double, so the
// snap of a float input coordinate is exact too.)
inline int32_t snap_to_subpixel(double v) {
  constexpr double kLimit = kGuardBandPx + 2;
  if (!(v > -kLimit)) v = -kLimit;  // also maps NaN, which callers reject earlier
  if (v > kLimit) v = kLimit;
  const double scaled = v * kSubpixelOne;
  const double below = __builtin_floor(scaled);
  const double fraction = scaled - below;
  int32_t result = static_cast<int32_t>(below);
  if (fraction > 0.5 || (fraction == 0.5 && (result & 1) != 0)) ++result;
  return result;
}

}  // namespace spectrast::raster
