// The firmware's display packer: linear Q8.24 RGB -> sRGB through a 4097-entry table -> RGB565
// with 4x4 ordered dithering, all in integers (same bits everywhere).
#pragma once

#include <cstdint>

#include "boards/firmware/firmware_scene.h"

namespace spectrast::firmware {

inline uint32_t encode_q16(int32_t linear_q24) {
  const int32_t i = linear_q24 <= 0 ? 0 : (linear_q24 >= (1 << 24) ? 4096 : linear_q24 >> 12);
  return kSrgbLut[i];
}

// Quantises v / 65535 to `max` steps: up when the fraction exceeds the Bayer threshold (b + 1/2)
// / 16.
inline uint32_t dither(uint32_t v, uint32_t max, uint32_t bayer) {
  const uint32_t s = v * max, q = s / 65535, frac = s % 65535;
  return q + (frac * 32 > (2 * bayer + 1) * 65535u && q < max ? 1 : 0);
}

inline uint16_t pack565(const fx::Rgb24& c, int32_t x, int32_t y) {
  static constexpr uint8_t kBayer4[4][4] = {
      {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  const uint32_t b = kBayer4[y & 3][x & 3];
  return uint16_t((dither(encode_q16(c.r), 31, b) << 11) | (dither(encode_q16(c.g), 63, b) << 5) |
                  dither(encode_q16(c.b), 31, b));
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
