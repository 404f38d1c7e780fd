// The firmware's display packer: linear Q8.24 RGB -> 16-bit sRGB code through a 4097-entry table
// -> any pixel layout (platform/pixel_layout.h: RGB565 with 4x4 ordered dithering), all in integers
// (same bits everywhere).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/frame_hash.h"
#include "platform/pixel_layout.h"
#include "runtime/display_pack.h"

namespace spectrast::firmware {

using runtime::lut_index;
using runtime::rgb565_round_up;

inline uint32_t encode_q16(int32_t linear_q24) {
  return kSrgbLut[lut_index(linear_q24)];
}

inline uint32_t pack_layout(const platform::PixelLayout& l, const fx::Rgb24& c, int32_t x,
                            int32_t y) {
  const uint16_t code[3] = {uint16_t(encode_q16(c.r)), uint16_t(encode_q16(c.g)),
                            uint16_t(encode_q16(c.b))};
  return platform::pack_pixel(l, code, x, y);
}

// pack_layout(kLayoutRgb565, ...) from the pre-quantised tables (runtime/display_pack.h): the
// same pixel, the divisions and threshold tests done at build time.
inline uint16_t pack_rgb565(const fx::Rgb24& c, uint32_t round_up) {
  return runtime::pack_rgb565(kQuant5, kQuant6, c, round_up);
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

}  // namespace spectrast::firmware
