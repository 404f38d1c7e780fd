// PNG (libpng's simplified API) and JPEG (libjpeg-turbo) images from their bytes, as 8-bit RGBA
// in the file's encoding (sRGB for the colour textures glTF and OBJ name). The format is found
// from the bytes' signature, not a name or MIME type. Sizes are checked before any pixel buffer
// is allocated: at most kMaxImageSide texels a side and kMaxImagePixels in all.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace spectrast::platform {

inline constexpr uint32_t kMaxImageSide = 32768;
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 26;

struct DecodedImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 4 per pixel, rows top to bottom; alpha 255 where the file has none
};

// "" and *out on success; else what is wrong with the bytes ("not a PNG or JPEG image", "a PNG
// of 0 x 0 pixels", libpng's or libjpeg's own message), for the caller to prefix with the place.
std::string decode_image(const uint8_t* bytes, size_t size, DecodedImage* out);

}  // namespace spectrast::platform
