#include "spectral/fixed/fixed_plan.h"

namespace spectrast::spectral::fixed {
namespace {

template <Model kModel, BakedSpecular kSpec>
auto baked_for(bool diffuse) {
  return diffuse ? &shade_baked<kModel, kSpec, true> : &shade_baked<kModel, kSpec, false>;
}
template <Model kModel>
auto baked_spec(BakedSpecular s, bool diffuse) {
  return s == BakedSpecular::kConstant ? baked_for<kModel, BakedSpecular::kConstant>(diffuse)
                                       : baked_for<kModel, BakedSpecular::kTable>(diffuse);
}
auto pick_baked(Model model, BakedSpecular s, bool diffuse) {
  if (s == BakedSpecular::kNone) return baked_for<Model::kLambert, BakedSpecular::kNone>(diffuse);
  return model == Model::kPhong ? baked_spec<Model::kPhong>(s, diffuse)
                                : baked_spec<Model::kBlinn>(s, diffuse);
}

template <Model kModel, SpecularKind kSpec>
auto sampled_for(bool diffuse) {
  return diffuse ? &shade_sampled<kModel, kSpec, true> : &shade_sampled<kModel, kSpec, false>;
}
template <Model kModel>
auto sampled_spec(SpecularKind s, bool diffuse) {
  // Every Fresnel kind runs through the same per-sample tables.
  return s == SpecularKind::kConstant ? sampled_for<kModel, SpecularKind::kConstant>(diffuse)
                                      : sampled_for<kModel, SpecularKind::kConductor>(diffuse);
}
auto pick_sampled(Model model, SpecularKind s, bool diffuse) {
  if (s == SpecularKind::kNone) return sampled_for<Model::kLambert, SpecularKind::kNone>(diffuse);
  return model == Model::kPhong ? sampled_spec<Model::kPhong>(s, diffuse)
                                : sampled_spec<Model::kBlinn>(s, diffuse);
}

}  // namespace

bool FixedPlan::build(const FramePlan& plan, const Mat3& m, double exposure, bool specialize) {
  mode_ = plan.mode().mode;
  if (mode_ == Mode::kReference) return false;
  count_ = plan.material_count();
  prepare_lights(plan.prepared_lights(), &lights_);
  if (mode_ == Mode::kSampled) {
    prepare_sampled_lights(plan.prepared_lights(), plan.prepared_samples(), m, exposure, &weights_);
  }
  for (uint32_t i = 0; i < count_; ++i) {
    const PreparedMaterial<double>& pm = plan.prepared_material(i);
    if (mode_ == Mode::kBaked) {
      prepare_baked(plan.baked(i), m, exposure, &baked_[i]);
      baked_fn_[i] = specialize ? pick_baked(pm.model, baked_[i].specular, pm.has_diffuse)
                                : pick_baked(pm.model == Model::kLambert ? Model::kBlinn : pm.model,
                                             BakedSpecular::kTable, true);
    } else {
      prepare_sampled(pm, &sampled_[i], plan.prepared_samples().count);
      sampled_fn_[i] = specialize
                           ? pick_sampled(pm.model, pm.specular, pm.has_diffuse)
                           : pick_sampled(pm.model == Model::kLambert ? Model::kBlinn : pm.model,
                                          SpecularKind::kConductor, true);
    }
  }
  return true;
}

Rgb24 FixedPlan::shade(uint32_t m, const ShadingInput& in) const {
  return mode_ == Mode::kBaked ? baked_fn_[m](in, baked_[m], lights_)
                               : sampled_fn_[m](in, sampled_[m], weights_, lights_);
}

}  // namespace spectrast::spectral::fixed
