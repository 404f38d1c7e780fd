// SpectrumParser's colours: {"srgb" | "rec2020" | "display_p3": [r, g, b]}, linear RGB in that
// space, uplifted to a spectrum (scene/rgb_uplift_fit.h: the build-time table refined by the fit)
// and tabulated at every nm of 360-830:
//   - a reflectance (k_d, a constant k_s, Schlick's F0): its channels in [0, 1], the spectrum
//     whose colour under the space's white (CIE D65) is that RGB;
//   - a light: any non-negative channels, m the largest, the spectrum 2 m s(rgb / 2 m) times D65
//     (pbrt-v4's RGBIlluminantSpectrum: the halving keeps the uplift off the reflectance
//     boundary), so a light of RGB (1, 1, 1) is D65's colour;
//   - an optical constant: the same without the white (pbrt-v4's RGBUnboundedSpectrum).
#include "scene/rgb_uplift_fit.h"
#include "scene/rgb_uplift_tables.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

bool SpectrumParser::is_rgb(const Json& j) {
  return j.is_object() && (j.contains("srgb") || j.contains("rec2020") || j.contains("display_p3"));
}

spectral::Spectrum SpectrumParser::from_rgb(const Json& j, const std::string& path,
                                            SpectrumUse use) const {
  r_.expect_keys(j, path, {"srgb", "rec2020", "display_p3"});
  if (j.size() != 1) r_.fail(path, "expected one colour space: srgb, rec2020 or display_p3");
  const std::string key = j.begin().key();
  const spectral::RgbColorSpace& space = key == "srgb"      ? spectral::kSrgb
                                         : key == "rec2020" ? spectral::kRec2020
                                                            : spectral::kDisplayP3;
  const std::string p = child(path, key);
  const Json& v = j[key];
  if (!v.is_array() || v.size() != 3) r_.fail(p, "expected [r, g, b], linear");
  double rgb[3];
  for (size_t c = 0; c < 3; ++c) {
    rgb[c] = r_.number(v[c], child(p, c));
    if (!(rgb[c] >= 0)) r_.fail(child(p, c), "a colour channel must not be negative");
    if (use == SpectrumUse::kReflectance && rgb[c] > 1)
      r_.fail(child(p, c), "a reflectance's colour takes channels in [0, 1] (linear)");
  }
  return colour(space, rgb, use, path);
}

spectral::Spectrum SpectrumParser::colour(const spectral::RgbColorSpace& space, const double in[3],
                                          SpectrumUse use, const std::string& path) const {
  double rgb[3] = {in[0], in[1], in[2]};
  const platform::TabulatedSpectrum* d65 = lib_.find("CIE-D65");
  if (d65 == nullptr) r_.fail(path, "the spectral library has no CIE-D65 for the colour's white");
  const spectral::Spectrum white = spectral::Spectrum::table(d65->view());
  const UpliftFit fit(lib_.observer(), white, space);
  double scale = 1;
  if (use != SpectrumUse::kReflectance) {
    const double m = std::max(rgb[0], std::max(rgb[1], rgb[2]));
    scale = m > 0 ? 2 * m : 1;
    for (double& c : rgb) c /= scale;
  }
  const spectral::SigmoidPolynomial s =
      uplift_refined(*uplift_table(space), fit, rgb[0], rgb[1], rgb[2]);
  std::vector<double> nm, value;
  for (int w = int(spectral::kUpliftLoNm); w <= int(spectral::kUpliftHiNm); ++w) {
    nm.push_back(w);
    value.push_back(scale * s.at(w) * (use == SpectrumUse::kLight ? white.at(w) : 1.0));
  }
  return table(std::move(nm), std::move(value), path, std::string(space.name) + " colour");
}

}  // namespace spectrast::scene
