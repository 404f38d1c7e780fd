// The firmware's display packer: linear Q8.24 RGB -> 16-bit sRGB code through a 4097-entry table
// -> any pixel layout (platform/pixel_layout.h: RGB565 with 4x4 ordered dithering), all in integers
// (same bits everywhere).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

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
// 31 - b for the Bayer value b at pixel (x, y): what pack_rgb565 adds before its shift.
struct Rgb565RoundUp {
  uint8_t at[4][4];
  constexpr Rgb565RoundUp() : at() {
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) at[y][x] = uint8_t(31 - platform::kBayer4[y][x]);
  }
  constexpr const uint8_t* operator[](int32_t y) const { return at[y]; }
};
inline constexpr Rgb565RoundUp kRgb565RoundUp{};
inline uint32_t rgb565_round_up(int32_t x, int32_t y) {
  return kRgb565RoundUp[y & 3][x & 3];
}
inline uint16_t pack_rgb565(const fx::Rgb24& c, uint32_t round_up) {
  // Channels in [0, 1), as nearly every lit pixel's are, index their tables without lut_index's
  // two tests each: one test for all three.
  const bool in_range = ((c.r | c.g | c.b) >> 24) == 0;
  const int32_t r = in_range ? c.r >> 12 : lut_index(c.r);
  const int32_t g = in_range ? c.g >> 12 : lut_index(c.g);
  const int32_t b = in_range ? c.b >> 12 : lut_index(c.b);
  return uint16_t(quantized_at(kQuant5, r, round_up) << 11 |
                  quantized_at(kQuant6, g, round_up) << 5 | quantized_at(kQuant5, b, round_up));
}
inline uint16_t pack_rgb565(const fx::Rgb24& c, int32_t x, int32_t y) {
  return pack_rgb565(c, rgb565_round_up(x, y));
}
// p at `out` as two bytes, little-endian (store_pixel's order): one halfword store on
// little-endian cores.
inline void store_rgb565(uint16_t p, uint8_t* out) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out, &p, 2);
  } else {
    out[0] = uint8_t(p), out[1] = uint8_t(p >> 8);
  }
}

// FNV-1a, continued over `n` more bytes: the frame hash every image prints.
constexpr uint64_t kFnvOffset = 1469598103934665603ull;
inline uint64_t fnv1a(uint64_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace spectrast::firmware
