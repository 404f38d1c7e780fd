#include "runtime/instance_state.h"
#include "runtime/packed_interpolate.h"
#include "spectral/variant.h"

namespace spectrast::runtime {
namespace {

using spectral::BakedSpecular;
using spectral::Model;

// A pixel's interpolation (packed_interpolate.h) and its kernel with everything it calls inlined
// (its vectors' normalisations, the lobe, the light loop): the firmware component's own copies, so
// other users of the microcontroller tier keep their code as it is, and the interpolated inputs go
// straight into the kernel's registers. The normal is made unit knowing its 16-bit scale
// (normalize_packed_normal); a short one, or a material sharper than the tier takes, goes through
// shade_baked_mcu whole.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse, fx::LightSet kLights>
[[gnu::flatten]] fx::Rgb24 flat_kernel(const Renderer::InstanceState& s,
                                       const PackedVertex* const corner[3], const int32_t q[3]) {
  fx::Vec3i position, normal;
  interpolate_packed(q, corner, &position, &normal);
  const fx::McuInput in = fx::mcu_input(position, normal, s.eye);
  fx::Vec3i n, v = in.to_eye;
  const bool sharp = kModel != Model::kLambert && s.material.shininess_q8 > fx::kMcuMaxShininessQ8;
  if (sharp || !normalize_packed_normal(normal, &n)) {
    return fx::shade_baked_mcu<kModel, kSpec, kDiffuse, kLights, DimmedMaterial>(
        in, s.material, *s.power, s.lights);
  }
  if (kModel != Model::kLambert && !fx::normalize_mcu(v)) return {0, 0, 0};  // Lambert needs no V
  return fx::shade_baked_mcu_unit<kModel, kSpec, kDiffuse, kLights>(position, n, v, s.material,
                                                                    *s.power, s.lights);
}

}  // namespace

// A material without a specular term shades as Lambert, whatever its model, as the host's frame
// plan does (spectral/variant.h's canonical form): the kernel then skips the lobe entirely.
Kernel select_kernel(const MaterialRecord& m, bool all_directional) {
  const spectral::BakedVariant v{Model(m.model), BakedSpecular(m.specular), m.has_diffuse != 0};
  return spectral::dispatch(
      v, [all_directional]<Model kModel, BakedSpecular kSpec, bool kDiffuse>() {
        return all_directional ? &flat_kernel<kModel, kSpec, kDiffuse, fx::LightSet::kDirectional>
                               : &flat_kernel<kModel, kSpec, kDiffuse, fx::LightSet::kAny>;
      });
}

// Where the lobe is 0, every model's terms are its cosine's alone: Lambert's, with the same
// diffuse arithmetic (model_terms.h, sum_lights), so the same bits; without a diffuse term they
// are black, which needs no kernel.
Kernel select_lobe_free_kernel(const MaterialRecord& m, bool all_directional) {
  if (m.has_diffuse == 0) return nullptr;
  return all_directional
             ? &flat_kernel<Model::kLambert, BakedSpecular::kNone, true, fx::LightSet::kDirectional>
             : &flat_kernel<Model::kLambert, BakedSpecular::kNone, true, fx::LightSet::kAny>;
}

}  // namespace spectrast::runtime
