// The fixed-point counterpart of the frame plan: integer tables for every material of a float
// plan (baked or sampled), with the specialised fixed kernel chosen per material the same way.
#pragma once

#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/mcu_kernels.h"
#include "spectral/fixed/prepare.h"
#include "spectral/frame_plan.h"

namespace spectrast::spectral::fixed {

// kExact: kernels.h (64-bit, exact root and power series). kFast: fast_kernels.h (32-bit, tables;
// baked mode only), with interpolate_fast for the attributes. kMcu: mcu_kernels.h (the fast
// tier's tables, high-word 32-bit products; baked mode only), with interpolate_mcu.
enum class FixedTier : uint8_t { kExact, kFast, kMcu };

class FixedPlan {
 public:
  // false for a reference plan (fixed point runs sampled and baked only) and for the fast and
  // microcontroller tiers of a sampled plan.
  bool build(const FramePlan& plan, const Mat3& rgb_from_xyz, double exposure, bool specialize,
             FixedTier tier = FixedTier::kExact);
  Rgb24 shade(uint32_t m, const ShadingInput& in) const;
  FixedTier tier() const { return tier_; }
  // The coefficients are prepared at 2^-range_shift() of their value and shade() restores its
  // output (prepare.h): 0 for every scene whose coefficients fit Q8.24.
  int range_shift() const { return range_shift_; }
  // The attributes at Q2.30 weights w, interpolated the way this tier's firmware does.
  Vec3 interpolate(const int32_t w[3], const Vec3& a, const Vec3& b, const Vec3& c) const;
  // count fragments of one triangle with material m: out[i] is shade(m, {interpolate(w[i],
  // position...), interpolate(w[i], normal...), eye}), the same bits, with the tier and the
  // kernel chosen once for the block instead of once a fragment (the host's fixed frames).
  void shade_triangle(uint32_t m, const Vec3 position[3], const Vec3 normal[3], const Vec3& eye,
                      const int32_t (*w)[3], int count, Rgb24* out) const;

  // The tables, for baking a scene into firmware (at 2^-range_shift() of their value).
  const Lights& lights() const { return lights_; }
  const BakedMaterial& baked(uint32_t m) const { return baked_[m]; }
  const PowerTable& power(uint32_t m) const { return power_[m]; }  // fast and mcu tiers

 private:
  Rgb24 shade_scaled(uint32_t m, const ShadingInput& in) const;  // at 2^-range_shift_
  using BakedFn = Rgb24 (*)(const ShadingInput&, const BakedMaterial&, const Lights&);
  using FastFn = Rgb24 (*)(const ShadingInput&, const BakedMaterial&, const PowerTable&,
                           const Lights&);
  using McuFn = Rgb24 (*)(const McuInput&, const BakedMaterial&, const PowerTable&, const Lights&);
  using McuTriangleFn = void (*)(const Vec3i[3], const Vec3i[3], const Vec3&, const int32_t (*)[3],
                                 int, const BakedMaterial&, const PowerTable&, const Lights&, int,
                                 Rgb24*);
  using SampledFn = Rgb24 (*)(const ShadingInput&, const SampledMaterial&, const SampledLights&,
                              const Lights&);
  Mode mode_ = Mode::kBaked;
  FixedTier tier_ = FixedTier::kExact;
  int range_shift_ = 0;
  uint32_t count_ = 0;
  Lights lights_{};
  SampledLights weights_{};
  BakedMaterial baked_[kMaxMaterials];
  SampledMaterial sampled_[kMaxMaterials];
  BakedFn baked_fn_[kMaxMaterials]{};
  FastFn fast_fn_[kMaxMaterials]{};
  McuFn mcu_fn_[kMaxMaterials]{};
  McuTriangleFn mcu_triangle_fn_[kMaxMaterials]{};
  PowerTable power_[kMaxMaterials];
  SampledFn sampled_fn_[kMaxMaterials]{};
};

}  // namespace spectrast::spectral::fixed
