// A light's spectrum replaced on the device: the pack's materials baked again against it, from
// the spectra the host packed (asset_format.h's SpectraRecord, pack_assets --spectra), in single
// precision, as spectral/bake.h bakes them on the host in double.
//
// Freestanding and without a table of its own: the sums are plain float multiplies and adds in a
// fixed order (the build's -ffp-contract=off), so the coefficients are the same bits on every
// target, the soft-float Cortex-M3 included. Its work: for each material, rows of the sum (k_d,
// the constant k_s, and the kBakedTableSize = 128 rows of a Fresnel table), each row seven float
// operations a sample (E_i f_i, then a multiply and an add for each channel). Its cost in
// instructions on the MPS2 images is in docs/firmware.md.
//
// Against the host's bake of the same spectrum the coefficients differ by float rounding over
// the samples and by where the luminance is taken: here on the pack's samples (sum_i E_i
// weight_y), on the host on the observer's own grid (observer.h irradiance_scale). Both are
// measured by tests/runtime/spectrum_bake_test.cpp.
#pragma once

#include <cstdint>

#include "runtime/asset_pack.h"

namespace spectrast::runtime {

enum class BakeError : uint8_t {
  kOk,
  kNoSpectra,    // the pack holds no spectra (pack_assets without --spectra)
  kNotReserved,  // the renderer's config has no memory for baked pairs (light_spectra)
  kLight,        // no such light in the pack
  kSampleCount,  // not one value for each of the pack's samples
  kValue,        // a value negative, NaN or infinite
  kDark,         // no luminance: the spectrum is 0 wherever the observer sees
  kRange,        // a baked colour reaches 128, past Q8.24 (dim the light at run time instead)
};
const char* to_string(BakeError error);

// Bakes every material of `pack` against light `light` with spectrum `values`: one value for each
// of pack.spectral_samples(), a spectral power per nm at a point sample and a line's power at a
// line sample, in any unit (scaled here so that the light's luminance Y is the irradiance it was
// packed with: a dimmer, not the spectrum, sets its brightness). out[m] for material m, laid out
// as the pack's pairs (BakedPairRecord): k_d, k_s and the Fresnel table in Q8.24 display RGB.
// On an error out[] may be partly written and must not be drawn from.
BakeError bake_light_spectrum(const AssetPack& pack, uint32_t light, const float* values,
                              uint32_t count, BakedPairRecord* out);

}  // namespace spectrast::runtime
