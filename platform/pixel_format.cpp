#include "platform/pixel_format.h"

#include <cmath>

namespace spectrast::platform {

PixelLayout layout_of(PixelFormat f) {
  switch (f) {
    case PixelFormat::kRgb565:
      return kLayoutRgb565;
    case PixelFormat::kRgb888:
      return kLayoutRgb888;
    case PixelFormat::kXrgb8888:
      return kLayoutXrgb8888;
  }
  return kLayoutRgb565;
}

bool parse_pixel_format(const std::string& name, PixelFormat* out) {
  if (name == "RGB565")
    *out = PixelFormat::kRgb565;
  else if (name == "RGB888")
    *out = PixelFormat::kRgb888;
  else if (name == "XRGB8888")
    *out = PixelFormat::kXrgb8888;
  else
    return false;
  return true;
}

std::string describe(const PixelLayout& l) {
  if (l == kLayoutRgb565) return "RGB565";
  if (l == kLayoutRgb888) return "RGB888";
  if (l == kLayoutXrgb8888) return "XRGB8888";
  auto field = [](const char* name, Bitfield b) {
    return std::string(name) + " " + std::to_string(b.offset) + ":" + std::to_string(b.length);
  };
  return std::to_string(l.bits_per_pixel) + " bpp, " + field("R", l.red) + " " +
         field("G", l.green) + " " + field("B", l.blue);
}

uint16_t srgb16_of(float linear) {
  const double c = linear <= 0 ? 0.0 : (linear >= 1 ? 1.0 : double(linear));
  const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return uint16_t(e * 65535.0 + 0.5);
}

void pack_pixel(const PixelLayout& l, int32_t x, int32_t y, const float rgb[3], uint8_t* out) {
  const uint16_t code[3] = {srgb16_of(rgb[0]), srgb16_of(rgb[1]), srgb16_of(rgb[2])};
  store_pixel(l, platform::pack_pixel(l, code, x, y), out);
}

void unpack_pixel_rgb8(const PixelLayout& l, const uint8_t* in, uint8_t rgb[3]) {
  const uint32_t word = load_pixel(l, in);
  rgb[0] = channel_to_8bit(word, l.red);
  rgb[1] = channel_to_8bit(word, l.green);
  rgb[2] = channel_to_8bit(word, l.blue);
}

}  // namespace spectrast::platform
