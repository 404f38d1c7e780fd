// Spectral data on a host: the CIE tables Debian's colord-data ships (CGATS, parsed by lcms2's
// IT8 reader; the wavelength grid read from SPECTRAL_START_NM / END_NM / BANDS, never from the
// field names), and the metals' optical constants in data/metals/ (CSV: wavelength_nm,n,k).
// Owns the arrays that spectral::TableView points into.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "spectral/observer.h"
#include "spectral/spectrum.h"

namespace spectrast::platform {

struct TabulatedSpectrum {
  std::string name;
  std::vector<double> nm, value;
  spectral::TableView view() const { return {nm.data(), value.data(), uint32_t(nm.size())}; }
};

// Every set of a CGATS spectral file, in order; a SAMPLE_ID column names the sets, else the
// file's DISPLAY property (or stem). Returns "" or an error naming the file.
std::string load_cgats_spectra(const std::string& path, std::vector<TabulatedSpectrum>* out);
// The same from the file's bytes; `name` is used in messages and for unnamed sets.
std::string load_cgats_spectra_from_memory(const std::string& bytes, const std::string& name,
                                           std::vector<TabulatedSpectrum>* out);

struct MetalConstants {
  TabulatedSpectrum n, k;
};
// Returns "" or an error naming the file and line.
std::string load_metal_csv(const std::string& path, MetalConstants* out);

inline constexpr const char* kDefaultColordDir = "/usr/share/colord";

// The CIE 1931 observer, illuminants A, C, D50, D55, D65, D93, E, F1-F12, the 15 test-colour
// samples, and the metals, loaded once. Names: "CIE-D65", "CIE-F11", "CIE-TCS07", and metals by
// symbol ("Au", "Ag", "Cu", "Al").
class SpectralLibrary {
 public:
  // colord_dir: where cmf/, illuminant/ and ref/ are; metals_dir: data/metals of the project.
  static std::unique_ptr<SpectralLibrary> load(const std::string& colord_dir,
                                               const std::string& metals_dir, std::string* error);

  const spectral::Observer& observer() const { return observer_; }
  const TabulatedSpectrum* find(const std::string& name) const;
  const MetalConstants* metal(const std::string& symbol) const;
  std::vector<std::string> names() const;  // every spectrum name, sorted

 private:
  std::vector<TabulatedSpectrum> cmf_;
  spectral::Observer observer_{};
  std::map<std::string, TabulatedSpectrum> spectra_;
  std::map<std::string, MetalConstants> metals_;
};

// The project's data/metals folder, found from this source tree at build time.
std::string default_metals_dir();

}  // namespace spectrast::platform
