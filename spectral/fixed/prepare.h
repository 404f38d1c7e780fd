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

// World-space float inputs to Q16.16 (positions must lie within +-16384 units).
ShadingInput to_fixed(const spectral::ShadingInput<float>& in);

// Display RGB in Q8.24 back to XYZ, for comparing with the float kernels.
Xyz xyz_of(const Rgb24& rgb, const Mat3& xyz_from_rgb, double exposure);

}  // namespace spectrast::spectral::fixed
