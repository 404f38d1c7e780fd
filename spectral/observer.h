// The CIE 1931 2-degree standard observer as three tables on one wavelength grid, and the
// spectral samples each mode integrates over: a set of wavelengths (or bands) with the XYZ weight
// each contributes. X = sum over samples of I_i * weight_i.x, likewise Y and Z.
#pragma once

#include <cstdint>

#include "spectral/spectrum.h"

namespace spectrast::spectral {

struct Xyz {
  double x = 0, y = 0, z = 0;
};

// xbar, ybar, zbar on a uniform grid (colord: 360-830 nm in 5 nm steps).
struct Observer {
  TableView xbar, ybar, zbar;  // share one nm array
  double step_nm = 5.0;

  double start_nm() const { return xbar.nm[0]; }
  double end_nm() const { return xbar.nm[xbar.count - 1]; }
  Xyz at(double nm) const;                 // linear interpolation
  Xyz integral(double a, double b) const;  // exact for the piecewise-linear functions
};

enum class SampleKind : uint8_t {
  kPoint,  // the data's native grid: value at nm, weight = cmf(nm) * step (the CIE sum)
  kBand,   // [lo, hi]: band average, weight = integral of cmf over the band
  kLine,   // an explicit line wavelength: a light's line power, weight = cmf(nm)
};

struct SpectralSample {
  SampleKind kind;
  double nm;      // point and line: the wavelength; band: its centre
  double lo, hi;  // band edges (point/line: nm, nm)
  Xyz weight;
};

inline constexpr uint32_t kMaxBands = 95;
inline constexpr uint32_t kMaxLines = 32;
inline constexpr uint32_t kMaxSamples = 128;  // the native 95-point grid or <= 95 bands, + lines
static_assert(kMaxSamples >= kMaxBands + kMaxLines);

// The wavelengths a mode shades at. Built before the frame; fixed capacity, no heap.
class SpectralSamples {
 public:
  // Reference: every point of the observer's native grid.
  static SpectralSamples native_grid(const Observer& observer);
  // Sampled: `bands` equal bands over [lo_nm, hi_nm] (1 to 95).
  static SpectralSamples bands(const Observer& observer, uint32_t bands, double lo_nm,
                               double hi_nm);

  // Adds one explicit line wavelength (deduplicated); false when full.
  bool add_line(const Observer& observer, double nm);
  // Adds every line of a light's spectrum; false when full.
  bool add_lines_of(const Observer& observer, const Spectrum& light);

  uint32_t count() const { return count_; }
  const SpectralSample& operator[](uint32_t i) const { return samples_[i]; }

  // What a light contributes at sample i: its continuous part (point value or band average), or
  // at a line sample the power of its lines at that wavelength.
  double light_value(const Spectrum& light, uint32_t i) const;
  // What a reflectance or optical constant is at sample i: point value or band average; at a
  // line sample, its value at the line's wavelength.
  double material_value(const Spectrum& s, uint32_t i) const;

  // Keeps only the samples where keep[i] is true, in order.
  void compact(const bool* keep);

 private:
  SpectralSample samples_[kMaxSamples];
  uint32_t count_ = 0;
};

// XYZ of the light alone, integrated on the native grid (plus its lines): the reference.
Xyz reference_xyz(const Observer& observer, const Spectrum& light);
// The factor that makes a white Lambertian surface lit head-on by `light` reach Y = irradiance.
double irradiance_scale(const Observer& observer, const Spectrum& light, double irradiance);

}  // namespace spectrast::spectral
