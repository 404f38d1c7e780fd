// The fixed-point counterpart of the frame plan: integer tables for every material of a float
// plan (baked or sampled), with the specialised fixed kernel chosen per material the same way.
#pragma once

#include "spectral/fixed/prepare.h"
#include "spectral/frame_plan.h"

namespace spectrast::spectral::fixed {

class FixedPlan {
 public:
  // false for a reference plan (fixed point runs sampled and baked only).
  bool build(const FramePlan& plan, const Mat3& rgb_from_xyz, double exposure, bool specialize);
  Rgb24 shade(uint32_t m, const ShadingInput& in) const;

  // The tables, for baking a scene into firmware.
  const Lights& lights() const { return lights_; }
  const BakedMaterial& baked(uint32_t m) const { return baked_[m]; }

 private:
  using BakedFn = Rgb24 (*)(const ShadingInput&, const BakedMaterial&, const Lights&);
  using SampledFn = Rgb24 (*)(const ShadingInput&, const SampledMaterial&, const SampledLights&,
                              const Lights&);
  Mode mode_ = Mode::kBaked;
  uint32_t count_ = 0;
  Lights lights_{};
  SampledLights weights_{};
  BakedMaterial baked_[kMaxMaterials];
  SampledMaterial sampled_[kMaxMaterials];
  BakedFn baked_fn_[kMaxMaterials]{};
  SampledFn sampled_fn_[kMaxMaterials]{};
};

}  // namespace spectrast::spectral::fixed
