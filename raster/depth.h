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

template <class Stored>
inline bool depth_passes(DepthFunc func, Stored incoming, Stored stored) {
  switch (func) {
    case DepthFunc::kLess:
      return incoming < stored;
    case DepthFunc::kLessEqual:
      return incoming <= stored;
    case DepthFunc::kAlways:
      return true;
  }
  return false;
}

}  // namespace spectrast::raster
