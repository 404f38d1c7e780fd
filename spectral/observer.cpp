#include "spectral/observer.h"

namespace spectrast::spectral {

Xyz Observer::at(double nm) const {
  const Spectrum x = Spectrum::table(xbar), y = Spectrum::table(ybar), z = Spectrum::table(zbar);
  return {x.at(nm), y.at(nm), z.at(nm)};
}

Xyz Observer::integral(double a, double b) const {
  const Spectrum x = Spectrum::table(xbar), y = Spectrum::table(ybar), z = Spectrum::table(zbar);
  return {x.integral(a, b), y.integral(a, b), z.integral(a, b)};
}

SpectralSamples SpectralSamples::native_grid(const Observer& o) {
  SpectralSamples s;
  for (uint32_t i = 0; i < o.xbar.count && s.count_ < kMaxSamples; ++i) {
    const double nm = o.xbar.nm[i];
    s.samples_[s.count_++] = {
        SampleKind::kPoint,
        nm,
        nm,
        nm,
        {o.xbar.value[i] * o.step_nm, o.ybar.value[i] * o.step_nm, o.zbar.value[i] * o.step_nm}};
  }
  return s;
}

SpectralSamples SpectralSamples::bands(const Observer& o, uint32_t bands, double lo, double hi) {
  SpectralSamples s;
  if (bands < 1) bands = 1;
  if (bands > kMaxBands) bands = kMaxBands;
  const double width = (hi - lo) / bands;
  for (uint32_t b = 0; b < bands; ++b) {
    const double a = lo + b * width, e = b + 1 == bands ? hi : lo + (b + 1) * width;
    s.samples_[s.count_++] = {SampleKind::kBand, 0.5 * (a + e), a, e, o.integral(a, e)};
  }
  return s;
}

bool SpectralSamples::add_line(const Observer& o, double nm) {
  for (uint32_t i = 0; i < count_; ++i) {
    if (samples_[i].kind == SampleKind::kLine && samples_[i].nm == nm) return true;
  }
  if (count_ == kMaxSamples) return false;
  samples_[count_++] = {SampleKind::kLine, nm, nm, nm, o.at(nm)};
  return true;
}

bool SpectralSamples::add_lines_of(const Observer& o, const Spectrum& light) {
  for (uint32_t i = 0; i < light.line_count(); ++i) {
    if (!add_line(o, light.line(i).nm)) return false;
  }
  return true;
}

double SpectralSamples::light_value(const Spectrum& light, uint32_t i) const {
  const SpectralSample& s = samples_[i];
  if (s.kind == SampleKind::kLine) {
    double power = 0;
    for (uint32_t k = 0; k < light.line_count(); ++k) {
      if (light.line(k).nm == s.nm) power += light.line(k).power;
    }
    return power;
  }
  if (s.kind == SampleKind::kBand) return light.band_average(s.lo, s.hi);
  return light.at(s.nm);
}

double SpectralSamples::material_value(const Spectrum& m, uint32_t i) const {
  const SpectralSample& s = samples_[i];
  return s.kind == SampleKind::kBand ? m.band_average(s.lo, s.hi) : m.at(s.nm);
}

void SpectralSamples::compact(const bool* keep) {
  uint32_t n = 0;
  for (uint32_t i = 0; i < count_; ++i) {
    if (keep[i]) samples_[n++] = samples_[i];
  }
  count_ = n;
}

Xyz reference_xyz(const Observer& o, const Spectrum& light) {
  SpectralSamples s = SpectralSamples::native_grid(o);
  s.add_lines_of(o, light);
  Xyz sum;
  for (uint32_t i = 0; i < s.count(); ++i) {
    const double v = s.light_value(light, i);
    sum.x += v * s[i].weight.x;
    sum.y += v * s[i].weight.y;
    sum.z += v * s[i].weight.z;
  }
  return sum;
}

double irradiance_scale(const Observer& o, const Spectrum& light, double irradiance) {
  const double y = reference_xyz(o, light).y;
  return y > 0 ? irradiance / y : 0.0;
}

}  // namespace spectrast::spectral
