#include "runtime/spectrum_bake.h"

#include "raster/snap.h"

namespace spectrast::runtime {
namespace {

// x in Q8.24, rounded half away from zero; false at or past 128 in magnitude (and for NaN):
// 2147483392 is the largest float below 2^31 that rounding up by a half cannot carry past it.
bool to_q24(float x, int32_t* out) {
  const float s = x * 16777216.0f;
  if (!(s <= 2147483392.0f && s >= -2147483392.0f)) return false;
  *out = int32_t(s < 0 ? s - 0.5f : s + 0.5f);
  return true;
}

// sum_i e_i f_i to_display_i in Q8.24, each channel summed in sample order.
bool display_sum(const SpectralSampleRecord* samples, const float* e, const float* f, uint32_t n,
                 int32_t out[3]) {
  float r = 0, g = 0, b = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const float p = e[i] * f[i];
    r += p * samples[i].to_display[0];
    g += p * samples[i].to_display[1];
    b += p * samples[i].to_display[2];
  }
  return to_q24(r, &out[0]) && to_q24(g, &out[1]) && to_q24(b, &out[2]);
}

// e: the light's n samples (n the pack's sample count).
bool bake_material(const AssetPack& pack, uint32_t material, const float* e, uint32_t n,
                   BakedPairRecord* out) {
  const SpectralSampleRecord* s = pack.spectral_samples();
  const MaterialSpectraRecord& r = pack.material_spectra(material);
  const auto spec = spectral::BakedSpecular(pack.material(material).specular);
  if (!display_sum(s, e, pack.floats(r.kd), n, out->kd)) return false;
  if (spec == spectral::BakedSpecular::kNone) {
    out->ks[0] = out->ks[1] = out->ks[2] = 0;
  } else if (!display_sum(s, e, pack.floats(r.ks), n, out->ks)) {
    return false;
  }
  for (int j = 0; j < spectral::kBakedTableSize; ++j) {
    if (spec == spectral::BakedSpecular::kTable) {
      if (!display_sum(s, e, pack.floats(r.fresnel) + size_t(j) * n, n, out->table[j]))
        return false;
    } else {  // as the host packs it: k_s flat (or 0), which no kernel of this tier reads
      for (int c = 0; c < 3; ++c) out->table[j][c] = out->ks[c];
    }
  }
  return true;
}

}  // namespace

const char* to_string(BakeError e) {
  switch (e) {
    case BakeError::kOk:
      return "ok";
    case BakeError::kNoSpectra:
      return "the asset pack holds no spectra (pack it with pack_assets --spectra)";
    case BakeError::kNotReserved:
      return "the renderer has no memory for baked pairs (RuntimeConfig::light_spectra)";
    case BakeError::kLight:
      return "no such light in the asset pack";
    case BakeError::kSampleCount:
      return "the spectrum needs one value for each of the pack's spectral samples";
    case BakeError::kValue:
      return "a spectrum value is negative, NaN or infinite";
    case BakeError::kDark:
      return "the spectrum has no luminance (0 wherever the observer sees)";
    case BakeError::kRange:
      return "a baked colour reaches 128, past the Q8.24 range (dim the light instead)";
  }
  return "unknown";
}

BakeError bake_light_spectrum(const AssetPack& pack, uint32_t light, const float* values,
                              uint32_t count, BakedPairRecord* out) {
  if (!pack.is_open() || !pack.has_spectra()) return BakeError::kNoSpectra;
  if (light >= pack.light_count()) return BakeError::kLight;
  const uint32_t n = pack.spectra().sample_count;
  if (values == nullptr || count != n) return BakeError::kSampleCount;
  const SpectralSampleRecord* s = pack.spectral_samples();
  float y = 0;
  for (uint32_t i = 0; i < n; ++i) {
    if (!(values[i] >= 0) || !raster::is_finite(values[i])) return BakeError::kValue;
    y += values[i] * s[i].weight_y;
  }
  if (!raster::is_finite(y)) return BakeError::kValue;
  if (!(y > 0)) return BakeError::kDark;
  // E_i: the spectrum at the packed light's luminance (spectral/observer.h irradiance_scale).
  const float scale = pack.light_irradiance(light) / y;
  float e[spectral::kMaxSamples];
  for (uint32_t i = 0; i < n; ++i) e[i] = values[i] * scale;
  for (uint32_t m = 0; m < pack.material_count(); ++m)
    if (!bake_material(pack, m, e, n, &out[m])) return BakeError::kRange;
  return BakeError::kOk;
}

}  // namespace spectrast::runtime
