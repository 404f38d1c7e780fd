// Converting the float plan's per-material and per-light data to the fixed-point kernels' integer
// tables: done before the frame on a host, or at build time for firmware. Colour coefficients
// become display RGB (the XYZ -> RGB matrix and exposure folded in) in Q8.24, saturated.
#pragma once

#include "spectral/color_space.h"
#include "spectral/fixed/kernels.h"

namespace spectrast::spectral::fixed {

uint32_t shininess_q8(double n);

void prepare_lights(const PreparedLights<double>& lights, Lights* out);

void prepare_baked(const spectral::BakedMaterial& baked, const Mat3& rgb_from_xyz, double exposure,
                   BakedMaterial* out);

void prepare_sampled(const PreparedMaterial<double>& material, SampledMaterial* out,
                     uint32_t sample_count);
void prepare_sampled_lights(const PreparedLights<double>& lights,
                            const PreparedSamples<double>& samples, const Mat3& rgb_from_xyz,
                            double exposure, SampledLights* out);

// The range shift: when a scene is so bright that a coefficient would not fit Q8.24 (|c| >= 128
// in display RGB, exposure applied), saturating each coefficient on its own gives a wrong
// picture (a sampled kernel's sum over bands of clipped weights of either sign can come out with
// the wrong sign). Instead every coefficient is prepared at 2^-s of its value, s the smallest
// shift that fits them all, the kernels run unchanged, and restore_range multiplies their output
// by 2^s, saturating: every channel then saturates towards the sign of its true sum. The cost is
// resolution: an output's absolute error grows by 2^s, which shows only in pixels far below the
// saturated ones (s > 0 only when the scene's coefficients pass 128).
inline constexpr int kMaxRangeShift = 62;
// The largest |display RGB coefficient| (exposure applied) that prepare_baked would convert for
// `baked`, and prepare_sampled_lights for the lights.
double baked_peak(const spectral::BakedMaterial& baked, const Mat3& rgb_from_xyz, double exposure);
double sampled_lights_peak(const PreparedLights<double>& lights,
                           const PreparedSamples<double>& samples, const Mat3& rgb_from_xyz,
                           double exposure);
// The smallest s with peak 2^(24 - s) < 2^31 - 1 (0 for every scene inside the range).
int range_shift_for(double peak);
// A kernel's output for coefficients prepared at 2^-shift, back at full scale, saturated.
Rgb24 restore_range(const Rgb24& c, int shift);

// World-space float inputs to Q16.16 (positions must lie within +-16384 units).
ShadingInput to_fixed(const spectral::ShadingInput<float>& in);

// Display RGB in Q8.24 back to XYZ, for comparing with the float kernels.
Xyz xyz_of(const Rgb24& rgb, const Mat3& xyz_from_rgb, double exposure);

}  // namespace spectrast::spectral::fixed
