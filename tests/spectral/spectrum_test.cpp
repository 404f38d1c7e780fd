// Spectrum kinds, band integration and table validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "spectral/output.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using spectral::Spectrum;

TEST(Spectrum, BandAveragesPreserveTheIntegralOfAnyTable) {
  const Spectrum f11 = named("CIE-F11");  // spiky: the worst case for point samples
  const double total = f11.integral(380, 780);
  for (uint32_t bands : {1u, 3u, 7u, 16u, 95u}) {
    const double width = 400.0 / bands;
    double sum = 0;
    for (uint32_t b = 0; b < bands; ++b)
      sum += f11.band_average(380 + b * width, 380 + (b + 1) * width) * width;
    EXPECT_NEAR(sum, total, 1e-9 * total) << bands;
  }
  // By hand: 0 at 400, 2 at 500, 2 at 600; over [450, 550] a trapezoid of 50 nm then 50 nm at 2.
  const double nm[] = {400, 500, 600}, v[] = {0, 2, 2};
  const Spectrum t = Spectrum::table({nm, v, 3});
  EXPECT_DOUBLE_EQ(t.integral(450, 550), 0.5 * (1 + 2) * 50 + 2 * 50);
  EXPECT_DOUBLE_EQ(t.integral(300, 400), 0.0);
  EXPECT_DOUBLE_EQ(t.at(450), 1.0);
  EXPECT_DOUBLE_EQ(t.at(650), 0.0);
}

TEST(Spectrum, GaussianIntegratesToItsAnalyticArea) {
  const Spectrum led = Spectrum::gaussian(530, 30);
  const double sigma = 30 / (2 * std::sqrt(2 * std::log(2.0)));
  EXPECT_NEAR(led.integral(300, 900), sigma * std::sqrt(2 * M_PI), 1e-9);
  EXPECT_NEAR(led.at(530 + 15), 0.5, 1e-12);  // half maximum at +-FWHM/2
}

TEST(Spectrum, BlackbodyFollowsPlanckAcrossItsRange) {
  for (double t : {1000.0, 2700.0, 6500.0, 20000.0}) {
    const Spectrum b = Spectrum::blackbody(t);
    // Ratio against Planck's law directly (c2 = 1.438776877e7 nm K).
    auto planck = [t](double nm) {
      return 1 / (std::pow(nm, 5) * std::expm1(1.438776877e7 / (nm * t)));
    };
    EXPECT_NEAR(b.at(400) / b.at(700), planck(400) / planck(700), 1e-9 * planck(400) / planck(700));
    EXPECT_TRUE(std::isfinite(b.integral(360, 830)));
    EXPECT_GT(b.integral(360, 830), 0);
    EXPECT_LE(b.at(550), 1.0 + 1e-12);
    // Simpson at 0.05 nm against a much finer midpoint sum.
    double fine = 0;
    for (int i = 0; i < 100000; ++i) fine += b.at(500 + (i + 0.5) * 1e-3) * 1e-3;
    EXPECT_NEAR(b.integral(500, 600), fine, 1e-8 * fine);
  }
}

TEST(Spectrum, LinesCarryTheirPowerAndHaveNoContinuousPart) {
  const spectral::Line l[] = {{532, 2.0}};
  const Spectrum laser = Spectrum::lines({l, 1}).scaled(3);
  EXPECT_EQ(laser.line_count(), 1u);
  EXPECT_DOUBLE_EQ(laser.line(0).power, 6.0);
  EXPECT_DOUBLE_EQ(laser.at(532), 0.0);
  EXPECT_DOUBLE_EQ(laser.integral(300, 900), 0.0);
  const spectral::Xyz xyz = spectral::reference_xyz(library().observer(), laser);
  const spectral::Xyz cmf = library().observer().at(532);
  EXPECT_DOUBLE_EQ(xyz.y, 6.0 * cmf.y);
}

TEST(Spectrum, TablesAreValidatedWithTheOffendingIndex) {
  uint32_t where = 99;
  const double nm[] = {400, 500, 600}, good[] = {0.1, 0.2, 0.3};
  EXPECT_EQ(spectral::validate_table({nm, good, 3}, &where), spectral::TableError::kOk);
  EXPECT_EQ(spectral::validate_table({nm, good, 1}, &where), spectral::TableError::kEmpty);
  const double negative[] = {0.1, -0.2, 0.3};
  EXPECT_EQ(spectral::validate_table({nm, negative, 3}, &where), spectral::TableError::kNegative);
  EXPECT_EQ(where, 1u);
  const double nan[] = {0.1, 0.2, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_EQ(spectral::validate_table({nm, nan, 3}, &where), spectral::TableError::kNotFinite);
  EXPECT_EQ(where, 2u);
  const double unsorted[] = {400, 600, 500};
  EXPECT_EQ(spectral::validate_table({unsorted, good, 3}, &where), spectral::TableError::kUnsorted);
  EXPECT_EQ(where, 2u);
  const double outside[] = {250, 500, 600};
  EXPECT_EQ(spectral::validate_table({outside, good, 3}, &where),
            spectral::TableError::kOutOfRange);
  EXPECT_STREQ(spectral::to_string(spectral::TableError::kUnsorted),
               "wavelengths must increase strictly");
}

TEST(Output, AdaptedSceneWhiteBecomesDisplayWhite) {
  const spectral::Xyz a_white = spectral::reference_xyz(library().observer(), named("CIE-A"));
  const auto adapted = spectral::OutputTransform::make(spectral::kSrgb, 2.0, true, a_white);
  const spectral::Xyz rgb = adapted.rgb(a_white);
  EXPECT_NEAR(rgb.x / rgb.y, 1.0, 1e-12);
  EXPECT_NEAR(rgb.z / rgb.y, 1.0, 1e-12);
  EXPECT_NEAR(rgb.y, 2.0 * a_white.y, 1e-9 * a_white.y);
  const auto plain = spectral::OutputTransform::make(spectral::kSrgb, 1.0, false, a_white);
  const spectral::Xyz warm = plain.rgb(a_white);
  EXPECT_GT(warm.x, 1.3 * warm.z);  // unadapted, illuminant A looks orange
}

}  // namespace
}  // namespace spectrast::test
