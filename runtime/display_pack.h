// Linear Q8.24 RGB to display pixels, in integers through the pack's tables (DisplayTables):
// the 16-bit sRGB code of linear i / 4096, then RGB565 with a 4x4 ordered dither (the same bits
// as platform::pack_pixel for that layout: the pack's quant5 / quant6 entries are built from
// platform::quantize_channel), or 8-bit channels rounded to nearest.
#pragma once

#include <cstdint>

#include "runtime/asset_format.h"
#include "runtime/renderer.h"
#include "spectral/fixed/kernels.h"

namespace spectrast::runtime {

// platform::kBayer4 (tests/runtime checks they agree).
inline constexpr uint8_t kBayer4[4][4] = {
    {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

inline int32_t lut_index(int32_t linear_q24) {
  return linear_q24 <= 0 ? 0 : (linear_q24 >= (1 << 24) ? 4096 : linear_q24 >> 12);
}

// 31 - b for the Bayer value b at pixel (x, y). A channel's quantised entry t = 32 q + k (k: how
// many of the 16 Bayer values round it up; 0 at the channel's maximum) rounds up when b < k:
// q + (b < k) = (t + 31 - b) >> 5, since k + 31 - b lies in [16, 47] and reaches 32 exactly when
// k > b. An add and a shift a channel, with 31 - b shared by the three.
struct Rgb565RoundUp {
  uint8_t at[4][4];
  constexpr Rgb565RoundUp() : at() {
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) at[y][x] = uint8_t(31 - kBayer4[y][x]);
  }
};
inline constexpr Rgb565RoundUp kRgb565RoundUp{};
inline uint32_t rgb565_round_up(int32_t x, int32_t y) {
  return kRgb565RoundUp.at[y & 3][x & 3];
}

// The RGB565 pixel of c from the 5- and 6-bit quantised tables.
inline uint16_t pack_rgb565(const uint16_t* quant5, const uint16_t* quant6,
                            const spectral::fixed::Rgb24& c, uint32_t round_up) {
  // Channels in [0, 1), nearly every lit pixel's, index the tables after one test for all three.
  const bool in_range = ((c.r | c.g | c.b) >> 24) == 0;
  const int32_t r = in_range ? c.r >> 12 : lut_index(c.r);
  const int32_t g = in_range ? c.g >> 12 : lut_index(c.g);
  const int32_t b = in_range ? c.b >> 12 : lut_index(c.b);
  return uint16_t(((quant5[r] + round_up) >> 5) << 11 | ((quant6[g] + round_up) >> 5) << 5 |
                  ((quant5[b] + round_up) >> 5));
}
inline uint16_t pack_rgb565(const DisplayTables& t, const spectral::fixed::Rgb24& c,
                            uint32_t round_up) {
  return pack_rgb565(t.quant5, t.quant6, c, round_up);
}

inline uint8_t channel8(const DisplayTables& t, int32_t linear_q24) {
  return uint8_t((uint32_t(t.srgb[lut_index(linear_q24)]) * 255u + 32767u) / 65535u);
}

// One pixel of `format` at `out` (x, y: its frame position, for the dither).
inline void store_pixel(const DisplayTables& t, PixelFormat format, const spectral::fixed::Rgb24& c,
                        int32_t x, int32_t y, uint8_t* out) {
  switch (format) {
    case PixelFormat::kRgb565:
    case PixelFormat::kRgb565Swapped: {
      const uint16_t p = pack_rgb565(t, c, rgb565_round_up(x, y));
      const bool swapped = format == PixelFormat::kRgb565Swapped;
      // Low byte first (or high, swapped): on a little-endian core, one halfword store.
      const uint16_t bytes =
          uint16_t(swapped == (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) ? (p >> 8 | p << 8) : p);
      __builtin_memcpy(out, &bytes, 2);
      return;
    }
    case PixelFormat::kRgb888:
      out[0] = channel8(t, c.r), out[1] = channel8(t, c.g), out[2] = channel8(t, c.b);
      return;
    case PixelFormat::kXrgb8888:
      out[0] = channel8(t, c.b), out[1] = channel8(t, c.g), out[2] = channel8(t, c.r);
      out[3] = 0;
      return;
  }
}

}  // namespace spectrast::runtime
