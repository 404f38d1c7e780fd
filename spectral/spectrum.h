// Spectral distributions as small value types: what a light emits, what a surface reflects, an
// optical constant. Wavelengths in nanometres (vacuum). Nothing here owns heap memory: a
// tabulated spectrum is a view over arrays that its owner keeps alive (a loader on a host,
// static tables generated at build time in firmware).
#pragma once

#include <cstdint>

namespace spectrast::spectral {

inline constexpr double kMinWavelengthNm = 300.0;  // the range any input may use
inline constexpr double kMaxWavelengthNm = 900.0;

// A piecewise-linear function through (nm[i], value[i]); zero outside [nm[0], nm[count-1]].
struct TableView {
  const double* nm = nullptr;
  const double* value = nullptr;
  uint32_t count = 0;
};

// A monochromatic line: all of `power` at one wavelength (a laser, a fluorescent peak). Lines are
// carried as explicit wavelengths through every mode, never point-sampled.
struct Line {
  double nm;
  double power;  // integral of the line, in the spectrum's unit times nm
};

struct LinesView {
  const Line* lines = nullptr;
  uint32_t count = 0;
};

enum class SpectrumKind : uint8_t { kConstant, kTable, kBlackbody, kGaussian, kLines };

class Spectrum {
 public:
  static Spectrum constant(double value);
  static Spectrum table(TableView table);
  // Planck's law for temperature kelvin, normalised to 1 at its peak within 300-900 nm.
  static Spectrum blackbody(double kelvin);
  // A Gaussian of unit peak (an LED), by centre and full width at half maximum.
  static Spectrum gaussian(double center_nm, double fwhm_nm);
  static Spectrum lines(LinesView lines);

  SpectrumKind kind() const { return kind_; }
  double scale() const { return scale_; }
  Spectrum scaled(double factor) const;

  // The continuous part at one wavelength (lines contribute nothing here; see line_view()).
  double at(double nm) const;
  // Exact integral of the continuous part over [a, b] (piecewise-linear tables integrate exactly,
  // a Gaussian through erf, a blackbody with composite Simpson at 0.05 nm).
  double integral(double a, double b) const;
  double band_average(double a, double b) const { return integral(a, b) / (b - a); }

  // Explicit lines, each with its power times scale().
  uint32_t line_count() const { return kind_ == SpectrumKind::kLines ? lines_.count : 0; }
  Line line(uint32_t i) const { return {lines_.lines[i].nm, lines_.lines[i].power * scale_}; }

  // True when the spectrum is zero at every wavelength (including a zero scale).
  bool is_zero() const;
  // True when the value does not depend on wavelength.
  bool is_constant() const { return kind_ == SpectrumKind::kConstant; }

 private:
  SpectrumKind kind_ = SpectrumKind::kConstant;
  double scale_ = 0.0;
  double p0_ = 0.0, p1_ = 0.0;  // blackbody: kelvin, peak; gaussian: centre, sigma
  TableView table_{};
  LinesView lines_{};
};

// Why a table cannot be used as a spectrum; kOk when it can.
enum class TableError : uint8_t { kOk, kEmpty, kNotFinite, kNegative, kUnsorted, kOutOfRange };
const char* to_string(TableError error);
// Checks the rules every tabulated spectrum obeys: at least two points, finite non-negative
// values, strictly increasing wavelengths inside [300, 900] nm. Sets *where to the offending index.
TableError validate_table(TableView table, uint32_t* where);

}  // namespace spectrast::spectral
