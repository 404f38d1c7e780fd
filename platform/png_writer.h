// 8-bit RGB PNG output through libpng, written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spectrast::platform {

// rgb holds width * height * 3 bytes, rows top to bottom. Returns "" or an error naming the file.
std::string write_png_rgb8(const std::string& path, int32_t width, int32_t height,
                           const std::vector<uint8_t>& rgb);

}  // namespace spectrast::platform
