// Spectra in a scene file: a number, a library name, a blackbody, a Gaussian, a line (or lines),
// a table, a file (two columns nm,value, or CGATS), or a colour (rgb_spectrum_parser.cpp). Tables
// and files take "unit": "fraction" (the default) or "percent". A reflectance must lie in [0, 1] at
// every wavelength of 360-830 nm.
#pragma once

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace spectrast::scene {

enum class SpectrumUse { kLight, kReflectance, kOpticalConstant };

class SpectrumParser {
 public:
  SpectrumParser(const JsonReader& reader, const platform::SpectralLibrary& lib, Scene& scene,
                 std::string base_dir)
      : r_(reader), lib_(lib), scene_(scene), base_dir_(std::move(base_dir)) {}

  spectral::Spectrum parse(const Json& j, const std::string& path, SpectrumUse use) const;
  // The largest value over 360-830 nm (at every nm) and where.
  static double peak(const spectral::Spectrum& s, double* at_nm);
  std::string resolve(const std::string& relative) const;
  // Linear RGB in `space` as a spectrum for `use` (rgb_spectrum_parser.cpp's rules), kept in the
  // scene's tables; `path` names it in messages.
  spectral::Spectrum colour(const spectral::RgbColorSpace& space, const double rgb[3],
                            SpectrumUse use, const std::string& path) const;
  // A spectrum file's contents: two columns (nm, value) or CGATS. `resolved` names it in messages.
  spectral::Spectrum from_text(const std::string& text, const std::string& resolved,
                               const std::string& path) const;

 private:
  spectral::Spectrum table(std::vector<double> nm, std::vector<double> value,
                           const std::string& path, const std::string& name) const;
  spectral::Spectrum from_file(const std::string& file, const std::string& path) const;
  spectral::Spectrum parse_any(const Json& j, const std::string& path, SpectrumUse use) const;
  static bool is_rgb(const Json& j);
  spectral::Spectrum from_rgb(const Json& j, const std::string& path, SpectrumUse use) const;
  double unit_scale(const Json& j, const std::string& path) const;  // "unit": 1 or 1/100

  const JsonReader& r_;
  const platform::SpectralLibrary& lib_;
  Scene& scene_;
  std::string base_dir_;
};

}  // namespace spectrast::scene
