// The firmware's display packer: linear Q8.24 RGB -> 16-bit sRGB code through a 4097-entry table
// -> any pixel layout (platform/pixel_layout.h: RGB565 with 4x4 ordered dithering), all in integers
// (same bits everywhere).
#pragma once

#include <cstdint>

#include "boards/firmware/firmware_scene.h"
#include "platform/pixel_layout.h"

namespace spectrast::firmware {

inline uint32_t encode_q16(int32_t linear_q24) {
  const int32_t i = linear_q24 <= 0 ? 0 : (linear_q24 >= (1 << 24) ? 4096 : linear_q24 >> 12);
  return kSrgbLut[i];
}

inline uint32_t pack_layout(const platform::PixelLayout& l, const fx::Rgb24& c, int32_t x,
                            int32_t y) {
  const uint16_t code[3] = {uint16_t(encode_q16(c.r)), uint16_t(encode_q16(c.g)),
                            uint16_t(encode_q16(c.b))};
  return platform::pack_pixel(l, code, x, y);
}

// FNV-1a, continued over `n` more bytes: the frame hash every image prints.
constexpr uint64_t kFnvOffset = 1469598103934665603ull;
inline uint64_t fnv1a(uint64_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace spectrast::firmware
