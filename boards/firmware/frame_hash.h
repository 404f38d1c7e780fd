// The frame hash every firmware program prints: FNV-1a 64 of the frame's rows in order, without
// stride padding.
#pragma once

#include <cstdint>

namespace spectrast::firmware {

constexpr uint64_t kFnvOffset = 1469598103934665603ull;
// FNV-1a, continued over `n` more bytes.
inline uint64_t fnv1a(uint64_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace spectrast::firmware
