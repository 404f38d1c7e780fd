#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "spectral/fixed/interpolate.h"

namespace {

using spectrast::spectral::fixed::q30_from_float_bits;

float from_bits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// The reading of a weight's bits against the multiply and conversion it stands in for (on cores
// without an FPU, bary_q30_inside): every significand pattern's edges and a stride through the
// rest, at every exponent below 2, both signs, and zero and the subnormals.
TEST(Q30FromFloatBits, EqualsTheMultiplyAndTruncationForEveryExponentBelowTwo) {
  uint64_t checked = 0;
  for (uint32_t sign = 0; sign < 2; ++sign) {
    for (uint32_t biased = 0; biased < 128; ++biased) {  // |b| < 2
      for (uint32_t m = 0; m < (1u << 23); m += (m < 4096 || m > (1u << 23) - 4096) ? 1 : 4093) {
        const float b = from_bits(sign << 31 | biased << 23 | m);
        ASSERT_EQ(q30_from_float_bits(b), int32_t(b * 1073741824.0f)) << b;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2'000'000u);
  EXPECT_EQ(q30_from_float_bits(1.0f), 1 << 30);
  EXPECT_EQ(q30_from_float_bits(std::nextafter(2.0f, 0.0f)), 2147483520);
  EXPECT_EQ(q30_from_float_bits(-0.0f), 0);
}

}  // namespace
