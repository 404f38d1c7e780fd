// 8-bit sRGB codes of linear values without a pow per channel. Level k (k = 1 .. 255) is the
// smallest float whose code by the transfer function (srgb_encode, IEC 61966-2-1, rounded to the
// nearest of 255 steps) is at least k; the code of v is the number of levels at or below it, so
// for every float the encoder gives exactly
//   uint8_t(srgb_encode(v) * 255 + 0.5)
// (srgb_encode is non-decreasing; tests/spectral/srgb8_test.cpp checks the identity around every
// level and across [0, 1]). NaN gives 0.
//
// The levels are found through a table indexed by v's exponent and top 8 mantissa bits: a
// bucket spans 2^-8 of v relative, across which the code moves by at most 0.42 (where the
// curve is steepest relative to v, in its power segment: d code / code = dv / (2.4 v)), so it
// holds at most one level, and one comparison finishes the code. Below 2^-13 every code is 0
// (level 1 lies at 1.52e-4 = 2^-12.7). 13 octaves x 256 buckets: 3,328 bytes and 1 KiB of
// levels.
#pragma once

#include <cstdint>

#include "spectral/color_space.h"

namespace spectrast::spectral {

class Srgb8Encoder {
 public:
  Srgb8Encoder() {
    level_[0] = 0;
    for (uint32_t k = 1; k < 256; ++k) level_[k] = smallest_reaching(k);
    level_[256] = __builtin_inff();  // no code above 255
    for (uint32_t b = 0; b < kBuckets; ++b) {
      bucket_code_[b] = uint8_t(code_of(__builtin_bit_cast(float, kFirstBucketBits + (b << 15))));
    }
  }

  uint8_t operator()(float linear) const {
    if (!(linear >= kSmallest)) return 0;  // NaN and everything below level 1
    if (linear >= 1.0f) return 255;
    const uint32_t bucket = (__builtin_bit_cast(uint32_t, linear) - kFirstBucketBits) >> 15;
    const uint32_t code = bucket_code_[bucket];
    return uint8_t(code + (linear >= level_[code + 1] ? 1u : 0u));
  }

  float level(uint32_t k) const { return level_[k]; }

 private:
  static constexpr float kSmallest = 0x1p-13f;
  static constexpr uint32_t kFirstBucketBits = __builtin_bit_cast(uint32_t, kSmallest);
  static constexpr uint32_t kBuckets = 13 * 256;  // [2^-13, 1)

  static uint32_t code_of(float v) { return uint32_t(srgb_encode(double(v)) * 255.0 + 0.5); }

  // Bisection over the bit patterns of the floats in (0, 1], which order as their values.
  static float smallest_reaching(uint32_t k) {
    uint32_t below = 0, at = 0x3f800000u;  // code_of(0) = 0 < k <= 255 = code_of(1)
    while (at - below > 1) {
      const uint32_t mid = below + (at - below) / 2;
      if (code_of(__builtin_bit_cast(float, mid)) >= k) {
        at = mid;
      } else {
        below = mid;
      }
    }
    return __builtin_bit_cast(float, at);
  }

  float level_[257];
  uint8_t bucket_code_[kBuckets];
};

}  // namespace spectrast::spectral
