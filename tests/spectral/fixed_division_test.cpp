// The fixed path's divisions by reciprocal (q_format.h) against the plain C++ division they
// replace, bit for bit: over the edges of the ranges the kernels use and a million random cases.
#include <gtest/gtest.h>

#include <random>

#include "spectral/fixed/power.h"
#include "spectral/fixed/q_format.h"
#include "spectral/fixed/vector.h"

namespace spectrast::test {
namespace {

namespace fx = spectral::fixed;

TEST(FixedDivision, ReciprocalQuotientEqualsDivisionEverywhere) {
  std::mt19937_64 rng(7);
  const uint64_t edges[] = {0,
                            1,
                            2,
                            3,
                            (uint64_t{1} << 32) - 1,
                            uint64_t{1} << 32,
                            (uint64_t{1} << 62) - 1,
                            uint64_t{1} << 62,
                            ~uint64_t{0} - 1,
                            ~uint64_t{0}};
  auto check = [](uint64_t a, uint64_t d) {
    ASSERT_EQ(fx::div_by_reciprocal(a, d, fx::reciprocal_of(d)), a / d) << a << " / " << d;
  };
  for (uint64_t d : {uint64_t{2}, uint64_t{3}, uint64_t{7}, uint64_t{1} << 30,
                     (uint64_t{1} << 31) + 12345, ~uint64_t{0} >> 1, ~uint64_t{0}}) {
    for (uint64_t a : edges) check(a, d);
    for (uint64_t k = 0; k < 4; ++k) check(d * k, d), check(d * k + d - 1, d);
  }
  for (int i = 0; i < 1000000; ++i) {
    const uint64_t a = rng() >> (rng() % 64);
    const uint64_t d = (rng() >> (rng() % 63)) | 2;
    check(a, d);
  }
}

TEST(FixedDivision, SmallDivisorsOfTheSeriesAreExact) {
  std::mt19937_64 rng(11);
  for (uint32_t k = 1; k <= fx::kMaxSmallDivisor; ++k) {
    for (uint64_t a :
         {uint64_t{0}, uint64_t{k - 1}, uint64_t{k}, ~uint64_t{0}, uint64_t{1} << 62}) {
      ASSERT_EQ(fx::div_small(a, k), a / k) << a << " / " << k;
    }
    for (int i = 0; i < 20000; ++i) {
      const uint64_t a = rng() >> (rng() % 64);
      ASSERT_EQ(fx::div_small(a, k), a / k) << a << " / " << k;
    }
  }
}

// normalize() rounds each component half away from zero: (num +- len / 2) / len in int64, as
// it did before the reciprocal; checked here against that expression directly.
TEST(FixedDivision, NormalizeRoundsAsTheSignedDivision) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 200000; ++i) {
    const int shift = int(rng() % 40);
    auto component = [&] { return int64_t(rng() >> 33) * (rng() % 2 ? 1 : -1) >> shift; };
    fx::Vec3 v{component(), component(), component()};
    if (v.x == 0 && v.y == 0 && v.z == 0) continue;
    // The reference: the same scaling and root as normalize(), then the int64 division.
    uint64_t m = fx::abs_u(v.x);
    m = fx::abs_u(v.y) > m ? fx::abs_u(v.y) : m;
    m = fx::abs_u(v.z) > m ? fx::abs_u(v.z) : m;
    const int s = fx::bit_length(m) - 31;
    int64_t c[3] = {v.x, v.y, v.z};
    for (int64_t& e : c) e = s > 0 ? e / (int64_t{1} << s) : e * (int64_t{1} << -s);
    const uint64_t len2 = uint64_t(c[0] * c[0]) + uint64_t(c[1] * c[1]) + uint64_t(c[2] * c[2]);
    uint64_t root = fx::isqrt64(len2);
    if (len2 - root * root > root) ++root;
    const int64_t len = int64_t(root);
    int64_t want[3];
    for (int k = 0; k < 3; ++k) {
      const int64_t num = c[k] * fx::kOne30;
      want[k] = (num + (num < 0 ? -len / 2 : len / 2)) / len;
    }
    ASSERT_TRUE(fx::normalize(v));
    ASSERT_EQ(v.x, want[0]);
    ASSERT_EQ(v.y, want[1]);
    ASSERT_EQ(v.z, want[2]);
  }
}

// pow_q30 returns zero without the logarithm once n d reaches the underflow bound; the full
// path (logarithm, product, exponential) must give that same zero, and equal results elsewhere.
TEST(FixedDivision, PowerUnderflowShortcutChangesNoResult) {
  std::mt19937_64 rng(17);
  auto full = [](uint64_t d, uint32_t n_q8) -> uint32_t {
    const fx::U128 p = fx::mul_full(fx::neg_log1m_q56(d), n_q8);
    if ((p.hi >> 8) != 0) return 0;
    const uint64_t t = (p.hi << 56) | (p.lo >> 8);
    return t >= (uint64_t{22} << 56) ? 0 : fx::exp_neg_q30(t);
  };
  for (int i = 0; i < 300000; ++i) {
    const uint64_t d = (rng() >> (2 + rng() % 60)) | 1;  // (0, 1) in Q0.62
    const uint32_t n_q8 = uint32_t(256 + rng() % (uint64_t{256} << (rng() % 20)));
    ASSERT_EQ(fx::pow_q30(d, n_q8), full(d, n_q8)) << d << " " << n_q8;
  }
}

}  // namespace
}  // namespace spectrast::test
