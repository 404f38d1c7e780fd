#include "platform/pixel_format.h"

#include <cmath>

namespace spectrast::platform {
namespace {

// 4x4 Bayer matrix, thresholds (i + 0.5) / 16.
constexpr uint8_t kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

double encode(float linear) {
  const double c = linear <= 0 ? 0.0 : (linear >= 1 ? 1.0 : double(linear));
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

// Quantises an encoded value in [0, 1] to `levels` - 1 steps with threshold t in (0, 1).
uint32_t dither(double v, uint32_t max, double t) {
  const double scaled = v * max;
  const double floor = std::floor(scaled);
  uint32_t q = uint32_t(floor) + (scaled - floor > t ? 1 : 0);
  return q > max ? max : q;
}

}  // namespace

const char* to_string(PixelFormat f) {
  switch (f) {
    case PixelFormat::kRgb565:
      return "RGB565";
    case PixelFormat::kRgb888:
      return "RGB888";
    case PixelFormat::kXrgb8888:
      return "XRGB8888";
  }
  return "?";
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

uint8_t srgb8_of(float linear) {
  return uint8_t(encode(linear) * 255.0 + 0.5);
}

void pack_pixel(PixelFormat f, int32_t x, int32_t y, const float rgb[3], uint8_t* out) {
  if (f == PixelFormat::kRgb565) {
    const double t = (kBayer4[y & 3][x & 3] + 0.5) / 16.0;
    const uint32_t r = dither(encode(rgb[0]), 31, t), g = dither(encode(rgb[1]), 63, t),
                   b = dither(encode(rgb[2]), 31, t);
    const uint16_t v = uint16_t((r << 11) | (g << 5) | b);
    out[0] = uint8_t(v & 0xff);
    out[1] = uint8_t(v >> 8);
    return;
  }
  const uint8_t r = srgb8_of(rgb[0]), g = srgb8_of(rgb[1]), b = srgb8_of(rgb[2]);
  if (f == PixelFormat::kRgb888) {
    out[0] = r;
    out[1] = g;
    out[2] = b;
  } else {
    out[0] = b;
    out[1] = g;
    out[2] = r;
    out[3] = 0;
  }
}

}  // namespace spectrast::platform
