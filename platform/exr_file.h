// OpenEXR output (and read-back, for tests and tools) through the OpenEXR 3.1 library: scanline
// images with any mix of HALF, FLOAT and UINT channels, the chromaticities attribute and string
// attributes, written atomically (temporary file, then rename).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "spectral/color_space.h"

namespace spectrast::platform {

enum class ExrType { kHalf, kFloat, kUint };

struct ExrChannel {
  std::string name;
  ExrType type;                 // how the file stores it
  std::vector<float> values;    // kHalf / kFloat: width * height
  std::vector<uint32_t> uints;  // kUint: width * height
};

struct ExrImage {
  int32_t width = 0, height = 0;
  std::vector<ExrChannel> channels;
  const spectral::RgbColorSpace* chromaticities = nullptr;  // written when set
  std::map<std::string, std::string> string_attributes;
};

// Returns "" or an error naming the file.
std::string write_exr(const std::string& path, const ExrImage& image);

struct ExrReadback {
  int32_t width = 0, height = 0;
  std::map<std::string, ExrType> types;
  std::map<std::string, std::vector<float>> values;    // HALF and FLOAT channels
  std::map<std::string, std::vector<uint32_t>> uints;  // UINT channels
  std::map<std::string, std::string> string_attributes;
  bool has_chromaticities = false;
  float chromaticities[8] = {};  // red xy, green xy, blue xy, white xy
};
std::string read_exr(const std::string& path, ExrReadback* out);

// The spectral EXR layout's channel name (Fichet et al., JCGT 2021): "S0.550,000000nm".
std::string spectral_channel_name(double nm);

}  // namespace spectrast::platform
