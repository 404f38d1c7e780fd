#include "spectral/fixed/fixed_plan.h"

#include <algorithm>

#include "spectral/fixed/interpolate.h"
#include "spectral/fixed/mcu_triangle.h"
#include "spectral/variant.h"

namespace spectrast::spectral::fixed {
namespace {

// The baked kernel families, one tier each: Family::kernel<model, specular, diffuse> is the
// instantiation, so one chooser serves them all.
struct ExactBaked {
  template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
  static constexpr auto kernel = &shade_baked<kModel, kSpec, kDiffuse>;
};
template <LightSet kLights = LightSet::kAny>
struct FastBaked {
  template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
  static constexpr auto kernel = &shade_baked_fast<kModel, kSpec, kDiffuse, kLights>;
};

template <LightSet kLights = LightSet::kAny>
struct McuBaked {
  template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
  static constexpr auto kernel = &shade_baked_mcu<kModel, kSpec, kDiffuse, kLights>;
};

template <LightSet kLights>
struct McuTriangle {
  template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
  static constexpr auto kernel = &shade_triangle_mcu<kModel, kSpec, kDiffuse, kLights>;
};

template <class Family>
auto pick_baked(Model model, BakedSpecular s, bool diffuse) {
  return dispatch(BakedVariant{model, s, diffuse},
                  []<Model kModel, BakedSpecular kSpec, bool kDiffuse>() {
                    return Family::template kernel<kModel, kSpec, kDiffuse>;
                  });
}

// Every Fresnel kind runs through the same per-sample tables: the conductor's kernel.
auto pick_sampled(Model model, SpecularKind s, bool diffuse) {
  const SpecularKind lobe =
      s == SpecularKind::kNone || s == SpecularKind::kConstant ? s : SpecularKind::kConductor;
  return dispatch_over<SpecularKind::kConstant, SpecularKind::kConductor>(
      SampledVariant{model, lobe, diffuse}, []<Model kModel, SpecularKind kSpec, bool kDiffuse>() {
        return &shade_sampled<kModel, kSpec, kDiffuse>;
      });
}

}  // namespace

bool FixedPlan::build(const FramePlan& plan, const Mat3& m, double exposure, bool specialize,
                      FixedTier tier) {
  mode_ = plan.mode().mode;
  tier_ = tier;
  if (mode_ == Mode::kReference || (tier != FixedTier::kExact && mode_ != Mode::kBaked))
    return false;
  count_ = plan.material_count();
  double peak = 0;
  if (mode_ == Mode::kSampled) {
    peak = sampled_lights_peak(plan.prepared_lights(), plan.prepared_samples(), m, exposure);
  } else {
    for (uint32_t i = 0; i < count_; ++i)
      peak = std::max(peak, baked_peak(plan.baked(i), m, exposure));
  }
  range_shift_ = range_shift_for(peak);
  for (int s = 0; s < range_shift_; ++s) exposure *= 0.5;  // exact
  prepare_lights(plan.prepared_lights(), &lights_);
  bool directional = true, domes = false;
  for (uint32_t l = 0; l < lights_.count; ++l) {
    directional = directional && lights_.light[l].type == LightType::kDirectional;
    domes = domes || lights_.light[l].type == LightType::kDome;
  }
  if (mode_ == Mode::kSampled) {
    prepare_sampled_lights(plan.prepared_lights(), plan.prepared_samples(), m, exposure, &weights_);
  }
  for (uint32_t i = 0; i < count_; ++i) {
    const PreparedMaterial<double>& pm = plan.prepared_material(i);
    if (mode_ == Mode::kBaked) {
      prepare_baked(plan.baked(i), m, exposure, &baked_[i]);
      const bool general = !specialize;
      const Model model = general && pm.model == Model::kLambert ? Model::kBlinn : pm.model;
      const BakedSpecular spec = general ? BakedSpecular::kTable : baked_[i].specular;
      const bool diffuse = general || pm.has_diffuse;
      baked_fn_[i] = pick_baked<ExactBaked>(model, spec, diffuse);
      if (tier != FixedTier::kExact) {
        // Domes take the kernels with their test (dome_terms.h); without them the light loop
        // has none.
        fast_fn_[i] = domes ? pick_baked<FastBaked<LightSet::kWithDomes>>(model, spec, diffuse)
                            : pick_baked<FastBaked<>>(model, spec, diffuse);
        mcu_fn_[i] = domes ? pick_baked<McuBaked<LightSet::kWithDomes>>(model, spec, diffuse)
                           : pick_baked<McuBaked<>>(model, spec, diffuse);
        mcu_triangle_fn_[i] =
            domes         ? pick_baked<McuTriangle<LightSet::kWithDomes>>(model, spec, diffuse)
            : directional ? pick_baked<McuTriangle<LightSet::kDirectional>>(model, spec, diffuse)
                          : pick_baked<McuTriangle<LightSet::kAny>>(model, spec, diffuse);
        make_power_table(baked_[i].shininess_q8, &power_[i]);
      }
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
  return restore_range(shade_scaled(m, in), range_shift_);
}

Rgb24 FixedPlan::shade_scaled(uint32_t m, const ShadingInput& in) const {
  if (mode_ != Mode::kBaked) return sampled_fn_[m](in, sampled_[m], weights_, lights_);
  switch (tier_) {
    case FixedTier::kFast:
      return fast_fn_[m](in, baked_[m], power_[m], lights_);
    case FixedTier::kMcu:
      return mcu_fn_[m](mcu_input(in), baked_[m], power_[m], lights_);
    case FixedTier::kExact:
      break;
  }
  return baked_fn_[m](in, baked_[m], lights_);
}

Vec3 FixedPlan::interpolate(const int32_t w[3], const Vec3& a, const Vec3& b, const Vec3& c) const {
  if (tier_ == FixedTier::kMcu) {
    const auto narrow32 = [](const Vec3& v) {  // attributes in the formats' range (kernels.h)
      return Vec3i{int32_t(v.x), int32_t(v.y), int32_t(v.z)};
    };
    const Vec3i v = interpolate_mcu(w, narrow32(a), narrow32(b), narrow32(c));
    return {v.x, v.y, v.z};
  }
  return tier_ == FixedTier::kFast ? interpolate_fast(w, a, b, c) : fixed::interpolate(w, a, b, c);
}

void FixedPlan::shade_triangle(uint32_t m, const Vec3 position[3], const Vec3 normal[3],
                               const Vec3& eye, const int32_t (*w)[3], int count,
                               Rgb24* out) const {
  if (mode_ == Mode::kBaked && tier_ == FixedTier::kMcu) {
    // The attributes are in the formats' range (kernels.h), so they narrow to int32 as
    // interpolate() narrows them.
    const auto narrow32 = [](const Vec3& v) {
      return Vec3i{int32_t(v.x), int32_t(v.y), int32_t(v.z)};
    };
    const Vec3i p[3] = {narrow32(position[0]), narrow32(position[1]), narrow32(position[2])};
    const Vec3i n[3] = {narrow32(normal[0]), narrow32(normal[1]), narrow32(normal[2])};
    mcu_triangle_fn_[m](p, n, eye, w, count, baked_[m], power_[m], lights_, range_shift_, out);
    return;
  }
  for (int i = 0; i < count; ++i) {
    const ShadingInput in{interpolate(w[i], position[0], position[1], position[2]),
                          interpolate(w[i], normal[0], normal[1], normal[2]), eye};
    out[i] = shade(m, in);
  }
}

}  // namespace spectrast::spectral::fixed
