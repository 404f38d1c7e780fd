#include "spectral/srgb8.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace {

using spectrast::spectral::Srgb8Encoder;

uint8_t by_formula(float v) {
  return uint8_t(spectrast::spectral::srgb_encode(double(v)) * 255.0 + 0.5);
}

float float_of(uint32_t bits) {
  return __builtin_bit_cast(float, bits);
}
uint32_t bits_of(float v) {
  return __builtin_bit_cast(uint32_t, v);
}

TEST(Srgb8, EqualsTheTransferFunctionAroundEveryLevel) {
  const Srgb8Encoder encode;
  for (uint32_t k = 1; k < 256; ++k) {
    const uint32_t at = bits_of(encode.level(k));
    for (uint32_t b = at - 64; b <= at + 64; ++b) {
      ASSERT_EQ(encode(float_of(b)), by_formula(float_of(b)))
          << "level " << k << ", " << float_of(b);
    }
  }
}

TEST(Srgb8, EqualsTheTransferFunctionAcrossZeroToOne) {
  const Srgb8Encoder encode;
  for (uint32_t b = 0; b <= bits_of(1.0f); b += 997) {
    ASSERT_EQ(encode(float_of(b)), by_formula(float_of(b))) << float_of(b);
  }
}

TEST(Srgb8, LevelOneLiesAboveWhereTheTableStarts) {
  const Srgb8Encoder encode;
  EXPECT_GT(encode.level(1), 0x1p-13f);
  EXPECT_EQ(encode(std::nextafter(0x1p-13f, 0.0f)), 0);
}

TEST(Srgb8, ClampsAndGivesNanZero) {
  const Srgb8Encoder encode;
  EXPECT_EQ(encode(-1.0f), 0);
  EXPECT_EQ(encode(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(encode(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(encode(1.0f), 255);
  EXPECT_EQ(encode(7.5f), 255);
  EXPECT_EQ(encode(std::numeric_limits<float>::infinity()), 255);
  // IEC 61966-2-1: 18% grey encodes to 0.4613561, code 117.6 -> 118; 0.0031308 to 0.04045.
  EXPECT_EQ(encode(0.18f), 118);
  EXPECT_EQ(encode(0.0031308f), 10);
}

}  // namespace
