#include "runtime/instance_state.h"

namespace spectrast::runtime {
namespace {

using spectral::BakedSpecular;
using spectral::Model;

// A pixel's interpolation and its kernel with everything it calls inlined (its vectors'
// normalisations, the lobe, the light loop): the firmware component's own copies, so other users
// of the microcontroller tier keep their code as it is, and the interpolated inputs go straight
// into the kernel's registers.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse, fx::LightSet kLights>
[[gnu::flatten]] fx::Rgb24 flat_kernel(const Renderer::InstanceState& s,
                                       const PackedVertex* const corner[3], const int32_t q[3]) {
  const auto position = [&](int k) {
    return fx::Vec3i{corner[k]->position[0], corner[k]->position[1], corner[k]->position[2]};
  };
  const auto normal = [&](int k) {
    return fx::Vec3i{corner[k]->normal[0], corner[k]->normal[1], corner[k]->normal[2]};
  };
  const fx::McuInput in =
      fx::mcu_input(fx::interpolate_mcu(q, position(0), position(1), position(2)),
                    fx::interpolate_mcu(q, normal(0), normal(1), normal(2)), s.eye);
  return fx::shade_baked_mcu<kModel, kSpec, kDiffuse, kLights, DimmedMaterial>(in, s.material,
                                                                               *s.power, s.lights);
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
