// Depth buffer element types and the depth test.
#pragma once

#include <cstdint>

#include "raster/config.h"

namespace spectrast::raster {

// 16-bit unsigned normalised depth: z in [0, 1] -> round(z * 65535).
struct DepthUnorm16 {
  using Stored = uint16_t;
  static Stored encode(float z) { return static_cast<Stored>(z * 65535.0f + 0.5f); }
};

// 32-bit float depth: z as is (window z is already in [0, 1]).
struct DepthFloat32 {
  using Stored = float;
  static Stored encode(float z) { return z; }
};

// The common case first, as a branch the compiler can fold into the caller's (a switch made it
// materialise a bool per pixel).
template <class Stored>
inline bool depth_passes(DepthFunc func, Stored incoming, Stored stored) {
  if (func == DepthFunc::kLess) return incoming < stored;
  if (func == DepthFunc::kLessEqual) return incoming <= stored;
  return func == DepthFunc::kAlways;
}

}  // namespace spectrast::raster
