#include "platform/png_writer.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <png.h>

#include "platform/atomic_file.h"

namespace spectrast::platform {
namespace {

std::string write_png_file(const std::string& temp, int32_t width, int32_t height,
                           const std::vector<uint8_t>& rgb) {
  FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) return std::string("cannot open for writing: ") + std::strerror(errno);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(file);
    return "libpng could not start";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return "libpng failed while writing";
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int32_t y = 0; y < height; ++y) {
    png_write_row(png, rgb.data() + static_cast<size_t>(y) * width * 3);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) return std::string("cannot close: ") + std::strerror(errno);
  return {};
}

}  // namespace

std::string write_png_rgb8(const std::string& path, int32_t width, int32_t height,
                           const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3) {
    return path + ": image size does not match its pixel data";
  }
  return write_atomically(
      path, [&](const std::string& temp) { return write_png_file(temp, width, height, rgb); });
}

}  // namespace spectrast::platform
