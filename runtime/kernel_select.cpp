#include "runtime/instance_state.h"

namespace spectrast::runtime {
namespace {

using spectral::BakedSpecular;
using spectral::Model;

// A kernel with everything it calls inlined (its vectors' normalisations, the lobe, the light
// loop): the firmware component's own copies, so other users of the microcontroller tier keep
// their code as it is. Measured on the sequence (docs/firmware.md): its costliest frame 28.75 M
// -> 27.75 M instructions on the Cortex-M7.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse, fx::LightSet kLights>
[[gnu::flatten]] fx::Rgb24 flat_kernel(const fx::McuInput& in, const DimmedMaterial& m,
                                       const fx::PowerTable& power, const fx::Lights& lights) {
  return fx::shade_baked_mcu<kModel, kSpec, kDiffuse, kLights, DimmedMaterial>(in, m, power,
                                                                               lights);
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
Kernel pick_lights(bool all_directional) {
  using fx::LightSet;
  return all_directional ? &flat_kernel<kModel, kSpec, kDiffuse, LightSet::kDirectional>
                         : &flat_kernel<kModel, kSpec, kDiffuse, LightSet::kAny>;
}

template <Model kModel, BakedSpecular kSpec>
Kernel pick_diffuse(bool diffuse, bool all_directional) {
  return diffuse ? pick_lights<kModel, kSpec, true>(all_directional)
                 : pick_lights<kModel, kSpec, false>(all_directional);
}

template <Model kModel>
Kernel pick_specular(BakedSpecular spec, bool diffuse, bool all_directional) {
  return spec == BakedSpecular::kTable
             ? pick_diffuse<kModel, BakedSpecular::kTable>(diffuse, all_directional)
             : pick_diffuse<kModel, BakedSpecular::kConstant>(diffuse, all_directional);
}

}  // namespace

// A material without a specular term shades as Lambert, whatever its model (as the host's
// frame plan does): the kernel then skips the lobe entirely.
Kernel select_kernel(const MaterialRecord& m, bool all_directional) {
  const auto spec = BakedSpecular(m.specular);
  const bool diffuse = m.has_diffuse != 0;
  if (spec == BakedSpecular::kNone || Model(m.model) == Model::kLambert)
    return pick_diffuse<Model::kLambert, BakedSpecular::kNone>(diffuse, all_directional);
  return Model(m.model) == Model::kPhong
             ? pick_specular<Model::kPhong>(spec, diffuse, all_directional)
             : pick_specular<Model::kBlinn>(spec, diffuse, all_directional);
}

}  // namespace spectrast::runtime
