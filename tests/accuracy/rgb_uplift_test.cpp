// The RGB-to-spectrum uplift (spectral/rgb_uplift.h) round trip, as the content issue asks it:
// a 33^3 grid of each colour space's RGB cube in, its spectrum, lit head-on by the space's white
// (CIE D65) and seen by the CIE 1931 observer, RGB out; CIEDE2000 between the two (lcms2).
// Colours a reflectance can reach come back within 0.01; the others (past the optimal-colour
// solid: a reflectance is at most 1) are counted and their worst reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "apps/cli_common.h"
#include "platform/color_difference.h"
#include "scene/rgb_uplift_fit.h"
#include "scene/rgb_uplift_tables.h"
#include "scene/scene.h"

namespace spectrast::test {
namespace {

struct RoundTrip {
  double mean = 0, worst = 0;       // over the colours that came back within the bound
  uint32_t within = 0, beyond = 0;  // colours within 0.01, and the others
  double worst_beyond = 0;          // the largest difference of the others
  double largest_spectrum = 0;      // every spectrum is a reflectance: at most 1
};

RoundTrip round_trip(const spectral::RgbColorSpace& space, const spectral::UpliftTable& t) {
  const auto lib = apps::load_library();
  const spectral::Observer& o = lib->observer();
  const spectral::Spectrum d65 = spectral::Spectrum::table(lib->find("CIE-D65")->view());
  // The white's XYZ (reflectance 1) for the normalisation and Lab's reference.
  const auto xyz = [&](const auto& reflectance) {
    spectral::Xyz v;
    double y = 0;
    for (uint32_t i = 0; i < o.xbar.count; ++i) {
      const double nm = o.xbar.nm[i], e = d65.at(nm);
      const double r = reflectance(nm);
      v.x += r * e * o.xbar.value[i], v.y += r * e * o.ybar.value[i];
      v.z += r * e * o.zbar.value[i];
      y += e * o.ybar.value[i];
    }
    return spectral::Xyz{v.x / y, v.y / y, v.z / y};
  };
  const spectral::Xyz white = xyz([](double) { return 1.0; });
  const spectral::Mat3 to_xyz = spectral::rgb_from_xyz(space).inverse();
  const scene::UpliftFit fit(o, d65, space);
  RoundTrip out;
  const int n = 33;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double rgb[3] = {double(i) / (n - 1), double(j) / (n - 1), double(k) / (n - 1)};
        const spectral::SigmoidPolynomial s = scene::uplift_refined(t, fit, rgb[0], rgb[1], rgb[2]);
        const spectral::Xyz got = xyz([&](double nm) { return s.at(nm); });
        const spectral::Xyz want = to_xyz * spectral::Xyz{rgb[0], rgb[1], rgb[2]};
        const double de = platform::delta_e2000(want, got, white);
        for (uint32_t q = 0; q < o.xbar.count; ++q)
          out.largest_spectrum = std::max(out.largest_spectrum, s.at(o.xbar.nm[q]));
        if (de <= 0.01) {
          out.mean += de, out.worst = std::max(out.worst, de), ++out.within;
        } else {
          ++out.beyond, out.worst_beyond = std::max(out.worst_beyond, de);
        }
      }
  out.mean /= std::max(1u, out.within);
  return out;
}

TEST(RgbUplift, RoundTripsEachSpacesGridWithinCiede2000OfAHundredth) {
  const spectral::RgbColorSpace* spaces[] = {&spectral::kSrgb, &spectral::kRec2020,
                                             &spectral::kDisplayP3};
  for (const spectral::RgbColorSpace* space : spaces) {
    const RoundTrip r = round_trip(*space, *scene::uplift_table(*space));
    std::printf("%s: %u of 35937 within 0.01 (mean %.5f, worst %.5f); %u beyond (worst %.3f)\n",
                space->name, r.within, r.mean, r.worst, r.beyond, r.worst_beyond);
    EXPECT_LE(r.largest_spectrum, 1.0) << space->name;
    EXPECT_LE(r.worst, 0.01) << space->name;
    // Every colour of sRGB is a reflectance's; the wider gamuts' most saturated are not.
    if (space == &spectral::kSrgb) {
      EXPECT_EQ(r.beyond, 0u);
    }
  }
}

// The same round trip through the renderer: a plane of k_d {"srgb": [r, g, b]} lit head-on by a
// light of colour {"srgb": [1, 1, 1]} (D65's spectrum) in reference mode renders as that RGB, to
// the frame's float precision.
TEST(RgbUplift, ASceneColourRendersAsItself) {
  const auto lib = apps::load_library();
  for (const auto& rgb :
       {std::array<double, 3>{0.8, 0.1, 0.05}, std::array<double, 3>{0.2, 0.6, 0.9},
        std::array<double, 3>{0.04, 0.04, 0.3}}) {
    char text[1024];
    std::snprintf(text, sizeof text, R"({
      "image": {"width": 8, "height": 8},
      "camera": {"type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0]},
      "spectral": {"mode": "reference"},
      "lights": [{"type": "directional", "direction": [0, 0, -1],
                  "spectrum": {"srgb": [1, 1, 1]}, "irradiance": 1.0}],
      "materials": {"m": {"model": "lambert", "kd": {"srgb": [%g, %g, %g]}}},
      "objects": [{"mesh": {"plane": {"size": [10, 10]}}, "material": "m"}]})",
                  rgb[0], rgb[1], rgb[2]);
    const auto s = scene::parse_scene(text, "test.json", *lib);
    scene::RenderOptions o;
    o.mode = spectral::ModeSpec{spectral::Mode::kReference, 0};
    scene::Renderer r(*s, o);
    scene::Frame f;
    r.render(f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.rgb[c], rgb[c], 2e-4) << c;
  }
}

}  // namespace
}  // namespace spectrast::test
