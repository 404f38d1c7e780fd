// The firmware's display packer: linear Q8.24 RGB -> 16-bit sRGB code through a 4097-entry table
// -> any pixel layout (platform/pixel_layout.h: RGB565 with 4x4 ordered dithering), all in integers
// (same bits everywhere).
#pragma once

#include <cstdint>

#include "boards/firmware/firmware_scene.h"
#include "platform/pixel_layout.h"

namespace spectrast::firmware {

inline int32_t lut_index(int32_t linear_q24) {
  return linear_q24 <= 0 ? 0 : (linear_q24 >= (1 << 24) ? 4096 : linear_q24 >> 12);
}
inline uint32_t encode_q16(int32_t linear_q24) {
  return kSrgbLut[lut_index(linear_q24)];
}

inline uint32_t pack_layout(const platform::PixelLayout& l, const fx::Rgb24& c, int32_t x,
                            int32_t y) {
  const uint16_t code[3] = {uint16_t(encode_q16(c.r)), uint16_t(encode_q16(c.g)),
                            uint16_t(encode_q16(c.b))};
  return platform::pack_pixel(l, code, x, y);
}

// pack_layout(kLayoutRgb565, ...) from the pre-quantised tables: the same pixel, the divisions and
// threshold tests done at build time. A channel rounds up when the Bayer value b (0 to 15) is
// below its k (0 to 16; 0 at the channel's maximum): q + (b < k). With the entry t = 32 q + k
// that is (t + 31 - b) >> 5, since k + 31 - b lies in [16, 47] and reaches 32 exactly when
// k > b: an add and a shift a channel, with 31 - b shared by the three.
inline uint32_t quantized_at(const uint16_t* table, int32_t index, uint32_t round_up) {
  return (table[index] + round_up) >> 5;
}
inline uint16_t pack_rgb565(const fx::Rgb24& c, int32_t x, int32_t y) {
  const uint32_t round_up = 31u - platform::kBayer4[y & 3][x & 3];
  // Channels in [0, 1), as nearly every lit pixel's are, index their tables without lut_index's
  // two tests each: one test for all three.
  const bool in_range = ((c.r | c.g | c.b) >> 24) == 0;
  const int32_t r = in_range ? c.r >> 12 : lut_index(c.r);
  const int32_t g = in_range ? c.g >> 12 : lut_index(c.g);
  const int32_t b = in_range ? c.b >> 12 : lut_index(c.b);
  return uint16_t(quantized_at(kQuant5, r, round_up) << 11 |
                  quantized_at(kQuant6, g, round_up) << 5 | quantized_at(kQuant5, b, round_up));
}

// FNV-1a, continued over `n` more bytes: the frame hash every image prints.
constexpr uint64_t kFnvOffset = 1469598103934665603ull;
inline uint64_t fnv1a(uint64_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace spectrast::firmware
