// Display pixel formats and packing linear RGB into them: the sRGB transfer function, then
// 8 bits per channel, or 5-6-5 with 4x4 ordered (Bayer) dithering so gradients do not band.
#pragma once

#include <cstdint>
#include <string>

namespace spectrast::platform {

enum class PixelFormat { kRgb565, kRgb888, kXrgb8888 };

inline int bytes_per_pixel(PixelFormat f) {
  return f == PixelFormat::kRgb565 ? 2 : f == PixelFormat::kRgb888 ? 3 : 4;
}
const char* to_string(PixelFormat f);
bool parse_pixel_format(const std::string& name, PixelFormat* out);

// Packs one pixel at (x, y) (the position selects the dither threshold). rgb is linear, [0, 1]
// after clamping. Byte order in memory: RGB565 little-endian (R in bits 15-11), RGB888 as R, G, B,
// XRGB8888 as a little-endian word 0x00RRGGBB (bytes B, G, R, 0).
void pack_pixel(PixelFormat f, int32_t x, int32_t y, const float rgb[3], uint8_t* out);

// The 8-bit sRGB code of a linear value.
uint8_t srgb8_of(float linear);

}  // namespace spectrast::platform
