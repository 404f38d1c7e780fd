#include "tools/pack_spectra.h"

#include <vector>

#include "spectral/kernels.h"

namespace spectrast::tools {
namespace {

using spectral::SpecularKind;

// The specular term of material m at sample i and cosine c, as spectral/bake.cpp tabulates it.
double specular_of(const spectral::PreparedMaterial<double>& m, uint32_t i, double c) {
  switch (m.specular) {
    case SpecularKind::kSchlick:
      return spectral::specular_at<SpecularKind::kSchlick>(m, i, c);
    case SpecularKind::kDielectric:
      return spectral::specular_at<SpecularKind::kDielectric>(m, i, c);
    case SpecularKind::kConductor:
      return spectral::specular_at<SpecularKind::kConductor>(m, i, c);
    default:
      return m.ks_a[i];
  }
}

}  // namespace

uint32_t append_spectra(const scene::Scene& s, const scene::Renderer& r, PackWriter& w) {
  const spectral::FramePlan& plan = r.plan();
  const spectral::PreparedSamples<double>& weights = plan.prepared_samples();
  const uint32_t n = weights.count;
  std::vector<runtime::MaterialSpectraRecord> materials;
  for (uint32_t m = 0; m < s.materials.size(); ++m) {
    const spectral::PreparedMaterial<double>& pm = plan.prepared_material(m);
    std::vector<float> kd(n), ks(n);
    for (uint32_t i = 0; i < n; ++i) kd[i] = float(pm.kd[i]), ks[i] = float(pm.ks_a[i]);
    runtime::MaterialSpectraRecord rec{w.append(kd), w.append(ks), 0};
    if (spectral::baked_specular_of(pm.specular) == spectral::BakedSpecular::kTable) {
      std::vector<float> table(size_t{spectral::kBakedTableSize} * n);
      for (int j = 0; j < spectral::kBakedTableSize; ++j) {
        const double c = double(j) / (spectral::kBakedTableSize - 1);
        for (uint32_t i = 0; i < n; ++i) table[size_t(j) * n + i] = float(specular_of(pm, i, c));
      }
      rec.fresnel = w.append(table);
    }
    materials.push_back(rec);
  }
  // Display RGB per unit of light at a sample: the XYZ weight through the output's matrix (its
  // primaries, adaptation and exposure), as prepare.cpp takes a baked XYZ to Q8.24.
  const spectral::Mat3& to_rgb = r.output().rgb_from_xyz;
  std::vector<runtime::SpectralSampleRecord> samples(n);
  for (uint32_t i = 0; i < n; ++i) {
    const spectral::SpectralSample& sample = plan.samples()[i];
    const spectral::Xyz rgb = to_rgb * spectral::Xyz{weights.wx[i], weights.wy[i], weights.wz[i]};
    samples[i] = {float(sample.nm),
                  uint32_t(sample.kind),
                  float(weights.wy[i]),
                  {float(rgb.x), float(rgb.y), float(rgb.z)}};
  }
  std::vector<float> irradiance;
  for (const spectral::Light& l : s.lights) irradiance.push_back(float(l.irradiance));
  const runtime::SpectraRecord rec{n, w.append(samples), w.append(irradiance), w.append(materials)};
  return w.append(&rec, sizeof rec);
}

}  // namespace spectrast::tools
