// The asset pack's bytes as the packer appends its records (asset_format.h): every record at a
// 4-byte boundary, the header's room kept at the start.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/asset_format.h"

namespace spectrast::tools {

class PackWriter {
 public:
  PackWriter() : bytes_(sizeof(runtime::PackHeader), 0) {}
  // Appends `n` bytes at a 4-byte boundary; the offset they start at.
  uint32_t append(const void* data, size_t n) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    const auto at = uint32_t(bytes_.size());
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
    return at;
  }
  template <class T>
  uint32_t append(const std::vector<T>& v) {
    return append(v.data(), v.size() * sizeof(T));
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

}  // namespace spectrast::tools
