#include "spectral/fixed/power_table.h"

#include <cmath>  // pow and floor only: the freestanding check allows libm's pure functions

namespace spectrast::spectral::fixed {

void make_power_table(uint32_t shininess_q8, PowerTable* out) {
  const double n = shininess_q8 / 256.0;
  constexpr double kOne = 1073741824.0;  // 2^30
  // lo^n = 2^-24, floored onto the Q2.30 grid; the span above it is at least 1.
  out->lo = int32_t(std::floor(std::pow(2.0, -24.0 / n) * kOne));
  if (out->lo >= (int32_t{1} << 30)) out->lo = (int32_t{1} << 30) - 1;
  const uint64_t span = (uint64_t{1} << 30) - uint64_t(out->lo);
  // scale = 2^(16 + shift) kPowerIntervals / span in [2^31, 2^32), rounded up so cos = 1 lands
  // on the last node (power_of clamps there) rather than just short of it. kPowerIntervals * 2^16
  // is 2^26, and span <= 2^30 keeps 26 + shift <= 61.
  int shift = 0;
  while (((uint64_t{1} << (26 + shift)) / span) < (uint64_t{1} << 31)) ++shift;
  out->shift = shift;
  const uint64_t num = uint64_t{1} << (26 + shift);
  const uint64_t up = (num + span - 1) / span;
  out->scale = up > 0xFFFFFFFFu ? 0xFFFFFFFFu : uint32_t(up);
  for (int i = 0; i <= kPowerIntervals; ++i) {
    const double c = (double(out->lo) + double(span) * i / kPowerIntervals) / kOne;
    out->value[i] = int32_t(std::floor(std::pow(c, n) * kOne + 0.5));
  }
}

}  // namespace spectrast::spectral::fixed
