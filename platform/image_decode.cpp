#include "platform/image_decode.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>
#include <png.h>

namespace spectrast::platform {
namespace {

std::string size_error(const char* format, uint64_t w, uint64_t h) {
  const std::string size = std::to_string(w) + " x " + std::to_string(h) + " pixels";
  if (w == 0 || h == 0) return std::string("a ") + format + " of " + size;
  return std::string("a ") + format + " of " + size + ", larger than the " +
         std::to_string(kMaxImageSide) + " a side and " + std::to_string(kMaxImagePixels) +
         " pixels a texture takes";
}

bool size_ok(uint64_t w, uint64_t h) {
  return w > 0 && h > 0 && w <= kMaxImageSide && h <= kMaxImageSide && w * h <= kMaxImagePixels;
}

std::string decode_png(const uint8_t* bytes, size_t size, DecodedImage* out) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes, size))
    return std::string("cannot read the PNG: ") + image.message;
  if (!size_ok(image.width, image.height)) {
    png_image_free(&image);
    return size_error("PNG", image.width, image.height);
  }
  image.format = PNG_FORMAT_RGBA;
  out->width = image.width, out->height = image.height;
  out->rgba.assign(size_t(PNG_IMAGE_SIZE(image)), 0);
  if (!png_image_finish_read(&image, nullptr, out->rgba.data(), 0, nullptr)) {
    const std::string why = std::string("cannot decode the PNG: ") + image.message;
    png_image_free(&image);
    *out = {};
    return why;
  }
  return "";
}

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_fail(j_common_ptr info) {
  JpegError* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

void jpeg_quiet(j_common_ptr, int) {}  // corrupt-data warnings: the decode goes on

// No C++ object with a destructor lives between setjmp and a longjmp back to it: the row
// buffer is the caller's, sized before the decode starts.
std::string decode_jpeg(const uint8_t* bytes, size_t size, DecodedImage* out) {
  jpeg_decompress_struct info;
  JpegError error;
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = jpeg_fail;
  error.manager.emit_message = jpeg_quiet;
  error.message[0] = 0;
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&info);
    return std::string("cannot decode the JPEG: ") + error.message;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  if (!size_ok(info.image_width, info.image_height)) {
    const std::string why = size_error("JPEG", info.image_width, info.image_height);
    jpeg_destroy_decompress(&info);
    return why;
  }
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    jpeg_destroy_decompress(&info);
    return "a CMYK JPEG: a texture takes greyscale or colour (YCbCr or RGB)";
  }
  info.out_color_space = JCS_EXT_RGBA;
  out->width = info.image_width, out->height = info.image_height;
  out->rgba.assign(size_t(out->width) * out->height * 4, 0);
  uint8_t* pixels = out->rgba.data();
  jpeg_start_decompress(&info);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels + size_t(info.output_scanline) * out->width * 4;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return "";
}

}  // namespace

std::string decode_image(const uint8_t* bytes, size_t size, DecodedImage* out) {
  *out = {};
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return decode_png(bytes, size, out);
  if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) {
    std::string why = decode_jpeg(bytes, size, out);
    if (!why.empty()) *out = {};
    return why;
  }
  return "not a PNG or JPEG image";
}

}  // namespace spectrast::platform
