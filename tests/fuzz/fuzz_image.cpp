// libFuzzer target: the texture image decoder (libpng, libjpeg-turbo and our size checks) on
// arbitrary bytes.
#include <cstddef>
#include <cstdint>

#include "platform/image_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spectrast::platform::DecodedImage image;
  const std::string why = spectrast::platform::decode_image(data, size, &image);
  // Decoded: the stated size, within the limits, 4 bytes a pixel. Not: nothing decoded.
  if (why.empty()) {
    if (image.width == 0 || image.height == 0 || image.width > spectrast::platform::kMaxImageSide ||
        image.height > spectrast::platform::kMaxImageSide)
      __builtin_trap();
    if (image.rgba.size() != size_t(image.width) * image.height * 4) __builtin_trap();
  } else if (!image.rgba.empty()) {
    __builtin_trap();
  }
  return 0;
}
