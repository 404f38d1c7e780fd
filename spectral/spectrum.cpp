#include "spectral/spectrum.h"

#include "spectral/math.h"

namespace spectrast::spectral {
namespace {

// CODATA 2018: second radiation constant c2 = h c / k_B, in nm K.
constexpr double kC2 = 1.438776877e7;
// Wien's displacement constant b, in nm K.
constexpr double kWien = 2.897771955e6;

// Planck's spectral radiance up to the constant 2 h c^2 (only ratios are used).
double planck_shape(double nm, double kelvin) {
  const double x = kC2 / (nm * kelvin);
  const double inv = 1.0 / nm;
  const double inv5 = inv * inv * inv * inv * inv;
  const double denom = expm1_d(x);
  return finite_d(denom) ? inv5 / denom : 0.0;
}

double table_at(const TableView& t, double nm) {
  if (!(nm >= t.nm[0] && nm <= t.nm[t.count - 1])) return 0.0;
  uint32_t lo = 0, hi = t.count - 1;
  while (hi - lo > 1) {
    const uint32_t mid = (lo + hi) / 2;
    (t.nm[mid] <= nm ? lo : hi) = mid;
  }
  const double f = (nm - t.nm[lo]) / (t.nm[hi] - t.nm[lo]);
  return t.value[lo] + f * (t.value[hi] - t.value[lo]);
}

double table_integral(const TableView& t, double a, double b) {
  double sum = 0.0;
  for (uint32_t i = 0; i + 1 < t.count; ++i) {
    const double x0 = t.nm[i], x1 = t.nm[i + 1];
    if (x1 <= a || x0 >= b) continue;
    const double u0 = a > x0 ? a : x0, u1 = b < x1 ? b : x1;
    const double slope = (t.value[i + 1] - t.value[i]) / (x1 - x0);
    const double f0 = t.value[i] + slope * (u0 - x0), f1 = t.value[i] + slope * (u1 - x0);
    sum += 0.5 * (f0 + f1) * (u1 - u0);
  }
  return sum;
}

}  // namespace

Spectrum Spectrum::constant(double value) {
  Spectrum s;
  s.kind_ = SpectrumKind::kConstant;
  s.scale_ = value;
  return s;
}

Spectrum Spectrum::table(TableView table) {
  Spectrum s;
  s.kind_ = SpectrumKind::kTable;
  s.scale_ = 1.0;
  s.table_ = table;
  return s;
}

Spectrum Spectrum::blackbody(double kelvin) {
  Spectrum s;
  s.kind_ = SpectrumKind::kBlackbody;
  s.p0_ = kelvin;
  double peak_nm = kWien / kelvin;
  peak_nm = peak_nm < kMinWavelengthNm ? kMinWavelengthNm
                                       : (peak_nm > kMaxWavelengthNm ? kMaxWavelengthNm : peak_nm);
  s.p1_ = planck_shape(peak_nm, kelvin);
  s.scale_ = 1.0;
  return s;
}

Spectrum Spectrum::gaussian(double center_nm, double fwhm_nm) {
  Spectrum s;
  s.kind_ = SpectrumKind::kGaussian;
  s.p0_ = center_nm;
  s.p1_ = fwhm_nm / 2.3548200450309493;  // 2 sqrt(2 ln 2)
  s.scale_ = 1.0;
  return s;
}

Spectrum Spectrum::lines(LinesView lines) {
  Spectrum s;
  s.kind_ = SpectrumKind::kLines;
  s.scale_ = 1.0;
  s.lines_ = lines;
  return s;
}

Spectrum Spectrum::scaled(double factor) const {
  Spectrum s = *this;
  s.scale_ *= factor;
  return s;
}

double Spectrum::at(double nm) const {
  switch (kind_) {
    case SpectrumKind::kConstant:
      return scale_;
    case SpectrumKind::kTable:
      return scale_ * table_at(table_, nm);
    case SpectrumKind::kBlackbody:
      return p1_ > 0 ? scale_ * planck_shape(nm, p0_) / p1_ : 0.0;
    case SpectrumKind::kGaussian: {
      const double z = (nm - p0_) / p1_;
      return scale_ * exp_d(-0.5 * z * z);
    }
    case SpectrumKind::kLines:
      return 0.0;
  }
  return 0.0;
}

double Spectrum::integral(double a, double b) const {
  switch (kind_) {
    case SpectrumKind::kConstant:
      return scale_ * (b - a);
    case SpectrumKind::kTable:
      return scale_ * table_integral(table_, a, b);
    case SpectrumKind::kBlackbody: {
      const int steps = 2 * static_cast<int>((b - a) / 0.1 + 1);  // even, <= 0.05 nm
      const double h = (b - a) / steps;
      double sum = at(a) + at(b);
      for (int i = 1; i < steps; ++i) sum += (i % 2 ? 4.0 : 2.0) * at(a + i * h);
      return sum * h / 3.0;
    }
    case SpectrumKind::kGaussian: {
      const double k = 1.0 / (1.4142135623730951 * p1_);
      return scale_ * p1_ * 1.2533141373155003 * (erf_d((b - p0_) * k) - erf_d((a - p0_) * k));
    }
    case SpectrumKind::kLines:
      return 0.0;
  }
  return 0.0;
}

bool Spectrum::is_zero() const {
  if (scale_ == 0.0) return true;
  switch (kind_) {
    case SpectrumKind::kTable:
      for (uint32_t i = 0; i < table_.count; ++i) {
        if (table_.value[i] != 0.0) return false;
      }
      return true;
    case SpectrumKind::kLines:
      for (uint32_t i = 0; i < lines_.count; ++i) {
        if (lines_.lines[i].power != 0.0) return false;
      }
      return true;
    default:
      return false;
  }
}

const char* to_string(TableError error) {
  switch (error) {
    case TableError::kOk:
      return "ok";
    case TableError::kEmpty:
      return "a table needs at least two points";
    case TableError::kNotFinite:
      return "values must be finite";
    case TableError::kNegative:
      return "values must not be negative";
    case TableError::kUnsorted:
      return "wavelengths must increase strictly";
    case TableError::kOutOfRange:
      return "wavelengths must lie within 300-900 nm";
  }
  return "unknown";
}

TableError validate_table(TableView t, uint32_t* where) {
  *where = 0;
  if (t.count < 2) return TableError::kEmpty;
  for (uint32_t i = 0; i < t.count; ++i) {
    *where = i;
    if (!finite_d(t.nm[i]) || !finite_d(t.value[i])) return TableError::kNotFinite;
    if (t.value[i] < 0) return TableError::kNegative;
    if (t.nm[i] < kMinWavelengthNm || t.nm[i] > kMaxWavelengthNm) return TableError::kOutOfRange;
    if (i > 0 && !(t.nm[i] > t.nm[i - 1])) return TableError::kUnsorted;
  }
  return TableError::kOk;
}

}  // namespace spectrast::spectral
