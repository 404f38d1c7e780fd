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

inline uint16_t pack565(const fx::Rgb24& c, int32_t x, int32_t y) {
  return uint16_t(pack_layout(platform::kLayoutRgb565, c, x, y));
}

// FNV-1a over a framebuffer's bytes.
inline uint64_t frame_hash(const uint16_t* fb, uint32_t pixels) {
  uint64_t h = 1469598103934665603ull;
  for (uint32_t i = 0; i < pixels; ++i) {
    h = (h ^ (fb[i] & 0xff)) * 1099511628211ull;
    h = (h ^ (fb[i] >> 8)) * 1099511628211ull;
  }
  return h;
}

}  // namespace spectrast::firmware
