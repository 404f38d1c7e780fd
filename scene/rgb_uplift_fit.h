// The fit behind the RGB-to-spectrum uplift (spectral/rgb_uplift.h): Gauss-Newton on a sigmoid
// polynomial's three coefficients for a colour's CIELAB under a colour space's white (Jakob and
// Hanika 2019, section 4). The build-time optimiser (tools/gen_rgb_uplift.cpp) fills the tables
// with it; a scene's colours start from the table and are refined with it, because trilinear
// interpolation of the coefficients alone leaves errors up to about 2 CIEDE2000 between nodes
// (measured at 32 nodes an axis: tests/accuracy/rgb_uplift_test.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "spectral/color_space.h"
#include "spectral/rgb_uplift.h"
#include "spectral/spectrum.h"

namespace spectrast::scene {

class UpliftFit {
 public:
  // The colour of a reflectance lit by `white` (a spectrum with the space's white point) and seen
  // by `observer` on its own grid, normalised so that a reflectance of 1 has Y = 1.
  UpliftFit(const spectral::Observer& observer, const spectral::Spectrum& white,
            const spectral::RgbColorSpace& space);

  // Gauss-Newton from c (its start) towards linear RGB `rgb`; at most `iterations` steps, each
  // bounded. Returns the CIELAB distance (Euclidean) left.
  double fit(const double rgb[3], spectral::SigmoidPolynomial* c, int iterations = 30) const;

  spectral::Xyz xyz(const spectral::SigmoidPolynomial& s) const {
    return xyz_of([&s](double nm) { return s.at(nm); });
  }
  // The same for any reflectance, a function of the wavelength in nm.
  template <class Reflectance>
  spectral::Xyz xyz_of(const Reflectance& r) const {
    spectral::Xyz v;
    for (size_t i = 0; i < nm_.size(); ++i) {
      const double s = r(nm_[i]);
      v.x += s * wx_[i], v.y += s * wy_[i], v.z += s * wz_[i];
    }
    return v;
  }
  spectral::Xyz xyz_of_rgb(const double rgb[3]) const;
  const spectral::Xyz& white() const { return white_; }

 private:
  void lab(const spectral::Xyz& v, double out[3]) const;

  spectral::Mat3 to_xyz_;
  std::vector<double> nm_, wx_, wy_, wz_;
  spectral::Xyz white_;
};

// The table's start refined by the fit: the spectrum of linear RGB in [0, 1]^3. Greys keep the
// table's constant spectrum (exact up to the white spectrum's own chromaticity against the
// space's white point).
spectral::SigmoidPolynomial uplift_refined(const spectral::UpliftTable& table, const UpliftFit& fit,
                                           double r, double g, double b);

}  // namespace spectrast::scene
