// The named pixel formats a board profile may give, and packing linear RGB into any pixel layout:
// the sRGB transfer function (IEC 61966-2-1) to a 16-bit code, then pixel_layout.h's packer.
#pragma once

#include <cstdint>
#include <string>

#include "platform/pixel_layout.h"

namespace spectrast::platform {

enum class PixelFormat { kRgb565, kRgb888, kXrgb8888 };

PixelLayout layout_of(PixelFormat f);
bool parse_pixel_format(const std::string& name, PixelFormat* out);
// "RGB565", "RGB888", "XRGB8888", or the bitfields ("32 bpp, R 0:8 G 8:8 B 16:8").
std::string describe(const PixelLayout& l);

// The 16-bit sRGB code of a linear value, clamped to [0, 1].
uint16_t srgb16_of(float linear);

// Packs one linear RGB pixel at (x, y) (the position selects the dither threshold).
void pack_pixel(const PixelLayout& l, int32_t x, int32_t y, const float rgb[3], uint8_t* out);

// What a stored pixel shows, as 8-bit RGB.
void unpack_pixel_rgb8(const PixelLayout& l, const uint8_t* in, uint8_t rgb[3]);

}  // namespace spectrast::platform
