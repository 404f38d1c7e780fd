// Published colorimetric figures: CIE 1931 chromaticities of illuminants from a white Lambertian
// patch lit head-on, the light normalisation, and colour-space matrices derived from primaries.
#include <gtest/gtest.h>

#include "spectral/color_space.h"
#include "tests/spectral/fixture.h"

namespace spectrast::test {
namespace {

using spectral::Light;
using spectral::Material;

spectral::Xyz white_patch(const std::string& illuminant, double irradiance) {
  Material white;
  white.kd = spectral::Spectrum::constant(1.0);
  Light light;
  light.direction = {0, 0, -1};
  light.spectrum = named(illuminant);
  light.irradiance = irradiance;
  const auto scene = prepare<double>(white, {light}, 0);
  return shade<double>(*scene, {0, 0, 1}, {0, 0, 5});
}

struct Published {
  const char* name;
  double x, y;
};

// CIE 15:2004 table T.3 / the brief.
class Chromaticity : public ::testing::TestWithParam<Published> {};

TEST_P(Chromaticity, WhiteLambertianPatchMatchesPublishedFigure) {
  const Published p = GetParam();
  const spectral::Xyz xyz = white_patch(p.name, 1.0);
  const spectral::Chromaticity c = spectral::chromaticity_of(xyz);
  EXPECT_NEAR(c.x, p.x, 5e-5) << p.name;
  EXPECT_NEAR(c.y, p.y, 5e-5) << p.name;
}

INSTANTIATE_TEST_SUITE_P(Illuminants, Chromaticity,
                         ::testing::Values(Published{"CIE-D65", 0.31271, 0.32902},
                                           Published{"CIE-D50", 0.34567, 0.35850},
                                           Published{"CIE-A", 0.44757, 0.40745}));

TEST(Colorimetry, FSeriesMatchCie15ToAboutTwoTenThousandths) {
  // CIE 15:2004 table T.8.2 (F2, F7, F11). The sum over 5 nm samples of these spiky spectra
  // reproduces the published values to about 2e-4 (F11's y is 2.15e-4 off): tolerance 2.5e-4.
  const Published f[] = {
      {"CIE-F2", 0.37208, 0.37529}, {"CIE-F7", 0.31292, 0.32933}, {"CIE-F11", 0.38052, 0.37713}};
  for (const Published& p : f) {
    const spectral::Chromaticity c = spectral::chromaticity_of(white_patch(p.name, 1.0));
    EXPECT_NEAR(c.x, p.x, 2.5e-4) << p.name;
    EXPECT_NEAR(c.y, p.y, 2.5e-4) << p.name;
  }
}

TEST(Colorimetry, IrradianceIsTheLuminanceOfAWhitePatchHeadOn) {
  for (double e : {1e-6, 1.0, 250.0, 1e9}) {
    EXPECT_NEAR(white_patch("CIE-D65", e).y / e, 1.0, 1e-6) << e;
    EXPECT_NEAR(white_patch("CIE-F11", e).y / e, 1.0, 1e-6) << e;
  }
}

TEST(Colorimetry, SrgbMatrixDerivedFromPrimariesMatchesIec61966) {
  const spectral::Mat3 to_xyz = spectral::rgb_from_xyz(spectral::kSrgb).inverse();
  // IEC 61966-2-1:1999 equation (F.2 inverse), four decimals as published.
  const double published[3][3] = {
      {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(to_xyz.m[i][j], published[i][j], 1e-4);
  const spectral::Xyz white =
      spectral::rgb_from_xyz(spectral::kSrgb) * spectral::xyz_of({0.3127, 0.3290});
  EXPECT_NEAR(white.x, 1, 1e-12);
  EXPECT_NEAR(white.y, 1, 1e-12);
  EXPECT_NEAR(white.z, 1, 1e-12);
}

TEST(Colorimetry, Rec2020LuminanceRowMatchesItuFigures) {
  const spectral::Mat3 to_xyz = spectral::rgb_from_xyz(spectral::kRec2020).inverse();
  // ITU-R BT.2020 luma coefficients: 0.2627, 0.6780, 0.0593.
  EXPECT_NEAR(to_xyz.m[1][0], 0.2627, 1e-4);
  EXPECT_NEAR(to_xyz.m[1][1], 0.6780, 1e-4);
  EXPECT_NEAR(to_xyz.m[1][2], 0.0593, 1e-4);
  const spectral::Mat3 p3 = spectral::rgb_from_xyz(spectral::kDisplayP3).inverse();
  // SMPTE EG 432-1 (P3-D65): Y = 0.2290 R + 0.6917 G + 0.0793 B.
  EXPECT_NEAR(p3.m[1][0], 0.2290, 1e-4);
  EXPECT_NEAR(p3.m[1][1], 0.6917, 1e-4);
  EXPECT_NEAR(p3.m[1][2], 0.0793, 1e-4);
}

TEST(Colorimetry, BradfordD65ToD50MatchesPublishedMatrix) {
  // Lindbloom's Bradford-adapted D65 -> D50 matrix (white points 0.95047/1.08883, 0.96422/0.82521).
  const spectral::Mat3 m = spectral::bradford({0.95047, 1.0, 1.08883}, {0.96422, 1.0, 0.82521});
  const double published[3][3] = {{1.0478112, 0.0228866, -0.0501270},
                                  {0.0295424, 0.9904844, -0.0170491},
                                  {-0.0092345, 0.0150436, 0.7521316}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.m[i][j], published[i][j], 1e-6);
  const spectral::Xyz w = m * spectral::Xyz{0.95047, 1.0, 1.08883};
  EXPECT_NEAR(w.x, 0.96422, 1e-12);
  EXPECT_NEAR(w.z, 0.82521, 1e-12);
}

TEST(Colorimetry, SrgbTransferFunctionPiecesMeet) {
  EXPECT_DOUBLE_EQ(spectral::srgb_encode(0), 0);
  EXPECT_DOUBLE_EQ(spectral::srgb_encode(1), 1);
  EXPECT_NEAR(spectral::srgb_encode(0.0031308), 0.0404500, 1e-6);
  EXPECT_NEAR(spectral::srgb_encode(0.0031309), 0.0404509, 1e-6);
  EXPECT_NEAR(spectral::srgb_encode(0.18), 0.4613561, 1e-6);
}

}  // namespace
}  // namespace spectrast::test
