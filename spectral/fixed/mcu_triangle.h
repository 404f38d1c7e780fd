// The microcontroller tier over a block of one triangle's fragments (the host renderer's fixed
// frames, FixedPlan::shade_triangle): each fragment's attributes interpolated as the firmware
// interpolates them (interpolate_mcu) and shaded by shade_baked_mcu, the same bits, with the
// kernel inlined into the loop, so the triangle's vertices, material and lights stay in registers
// and nothing is called per fragment. LightSet::kDirectional where every light of the frame is
// directional: the same bits as kAny for those lights (fast_kernels.h).
#pragma once

#include <cstdint>

#include "spectral/fixed/mcu_kernels.h"
#include "spectral/fixed/prepare.h"

namespace spectrast::spectral::fixed {

template <Model kModel, BakedSpecular kSpec, bool kDiffuse, LightSet kLights>
[[gnu::flatten]] void shade_triangle_mcu(const Vec3i position[3], const Vec3i normal[3],
                                         const Vec3& eye, const int32_t (*w)[3], int count,
                                         const BakedMaterial& m, const PowerTable& power,
                                         const Lights& lights, int range_shift, Rgb24* out) {
  for (int i = 0; i < count; ++i) {
    const McuInput in = mcu_input(interpolate_mcu(w[i], position[0], position[1], position[2]),
                                  interpolate_mcu(w[i], normal[0], normal[1], normal[2]), eye);
    const Rgb24 c = shade_baked_mcu<kModel, kSpec, kDiffuse, kLights>(in, m, power, lights);
    out[i] = range_shift == 0 ? c : restore_range(c, range_shift);
  }
}

}  // namespace spectrast::spectral::fixed
