// A display's pixel layout as fbdev reports it (struct fb_var_screeninfo's bits_per_pixel and
// red/green/blue bitfields), and the integer packer from sRGB-encoded 16-bit codes into it.
// Pure integer arithmetic, no OS: the firmware (boards/firmware) packs with the same code as the
// host, so a frame's bytes are the same on every machine.
//
// Pixels are little-endian words of bits_per_pixel bits (16, 24 or 32), as fbdev stores them.
// A channel of `length` bits at `offset` holds the code v / 65535 quantised to 2^length - 1
// steps: fields narrower than 8 bits use a 4x4 ordered (Bayer) dither, rounding up when the
// fraction exceeds (b + 1/2) / 16, so gradients do not band; fields of 8 bits or more round to
// nearest.
#pragma once

#include <cstdint>

namespace spectrast::platform {

struct Bitfield {
  uint8_t offset = 0, length = 0;
  constexpr bool operator==(const Bitfield&) const = default;
};

struct PixelLayout {
  uint8_t bits_per_pixel = 16;
  Bitfield red{11, 5}, green{5, 6}, blue{0, 5};
  constexpr int bytes_per_pixel() const { return bits_per_pixel / 8; }
  constexpr bool operator==(const PixelLayout&) const = default;
};

constexpr PixelLayout kLayoutRgb565{16, {11, 5}, {5, 6}, {0, 5}};
constexpr PixelLayout kLayoutRgb888{24, {0, 8}, {8, 8}, {16, 8}};    // bytes R, G, B
constexpr PixelLayout kLayoutXrgb8888{32, {16, 8}, {8, 8}, {0, 8}};  // bytes B, G, R, X
constexpr PixelLayout kLayoutXbgr8888{32, {0, 8}, {8, 8}, {16, 8}};  // bytes R, G, B, X
constexpr PixelLayout kLayoutBgr565{16, {0, 5}, {5, 6}, {11, 5}};

// Why a layout cannot be packed, or nullptr: 16, 24 or 32 bits; each field 1-16 bits, inside the
// pixel, not overlapping another.
inline const char* layout_problem(const PixelLayout& l) {
  if (l.bits_per_pixel != 16 && l.bits_per_pixel != 24 && l.bits_per_pixel != 32)
    return "bits_per_pixel is not 16, 24 or 32";
  const Bitfield f[3] = {l.red, l.green, l.blue};
  uint32_t used = 0;
  for (const Bitfield& b : f) {
    if (b.length < 1 || b.length > 16) return "a channel is not 1 to 16 bits long";
    if (b.offset + b.length > l.bits_per_pixel) return "a channel lies outside the pixel";
    const uint32_t mask = ((1u << b.length) - 1) << b.offset;
    if (used & mask) return "two channels overlap";
    used |= mask;
  }
  return nullptr;
}

// 4x4 Bayer matrix; threshold (b + 1/2) / 16.
constexpr uint8_t kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// code / 65535 as a `length`-bit channel value at pixel (x, y). code * max < 2^32 for length <= 16.
inline uint32_t quantize_channel(uint32_t code, uint32_t length, int32_t x, int32_t y) {
  const uint32_t max = (1u << length) - 1;
  const uint32_t scaled = code * max;
  if (length >= 8) return (scaled + 32767) / 65535;
  const uint32_t q = scaled / 65535, frac = scaled % 65535;
  const uint32_t bayer = kBayer4[y & 3][x & 3];
  // frac / 65535 > (2 bayer + 1) / 32, in integers: frac * 32 < 2^21.
  return q + (frac * 32 > (2 * bayer + 1) * 65535u && q < max ? 1 : 0);
}

// The pixel word for sRGB codes (0..65535 each) at (x, y).
inline uint32_t pack_pixel(const PixelLayout& l, const uint16_t srgb[3], int32_t x, int32_t y) {
  return (quantize_channel(srgb[0], l.red.length, x, y) << l.red.offset) |
         (quantize_channel(srgb[1], l.green.length, x, y) << l.green.offset) |
         (quantize_channel(srgb[2], l.blue.length, x, y) << l.blue.offset);
}

inline void store_pixel(const PixelLayout& l, uint32_t word, uint8_t* out) {
  for (int i = 0; i < l.bytes_per_pixel(); ++i) out[i] = uint8_t(word >> (8 * i));
}

inline uint32_t load_pixel(const PixelLayout& l, const uint8_t* in) {
  uint32_t word = 0;
  for (int i = 0; i < l.bytes_per_pixel(); ++i) word |= uint32_t(in[i]) << (8 * i);
  return word;
}

// A channel widened to 8 bits by repeating its high bits (5-bit 31 -> 255), for previews.
inline uint8_t channel_to_8bit(uint32_t word, Bitfield b) {
  const uint32_t v = (word >> b.offset) & ((1u << b.length) - 1);
  if (b.length >= 8) return uint8_t(v >> (b.length - 8));
  uint32_t wide = 0;
  for (int shift = 8 - b.length; shift > -int(b.length); shift -= b.length)
    wide |= shift >= 0 ? v << shift : v >> -shift;
  return uint8_t(wide);
}

}  // namespace spectrast::platform
