// The shading kernels' variant space, defined once: a key of lighting model, specular kind and
// diffuse term (Variant); its canonical form, which every chooser takes (a material without a
// specular term, or of the Lambert model, shades as Lambert without a lobe); its names; and the
// one switch from a key known at run time to a kernel instantiated at compile time (dispatch).
// The frame plan (frame_plan.cpp), the fixed-point plan (fixed/fixed_plan.cpp), the firmware
// component (runtime/kernel_select.cpp) and the firmware generator (tools/bake_firmware_scene.cpp)
// all choose through it, so they cannot disagree on which kernel a material gets.
#pragma once

#include <cstdint>

#include "spectral/bake.h"
#include "spectral/material.h"

namespace spectrast::spectral {

template <class Specular>
struct Variant {
  Model model = Model::kLambert;
  Specular specular = Specular::kNone;
  bool diffuse = false;
  friend constexpr bool operator==(const Variant&, const Variant&) = default;
};
using BakedVariant = Variant<BakedSpecular>;   // baked kernels: their specular's shape
using SampledVariant = Variant<SpecularKind>;  // spectral kernels: the specular's physics

template <class Specular>
constexpr Variant<Specular> canonical(Variant<Specular> v) {
  if (v.specular == Specular::kNone || v.model == Model::kLambert)
    return {Model::kLambert, Specular::kNone, v.diffuse};
  return v;
}

// The enumerators' names as C++ spells them (the firmware generator writes kernels by name).
constexpr const char* enumerator_name(Model m) {
  return m == Model::kPhong ? "kPhong" : (m == Model::kBlinn ? "kBlinn" : "kLambert");
}
constexpr const char* enumerator_name(BakedSpecular s) {
  return s == BakedSpecular::kConstant ? "kConstant"
                                       : (s == BakedSpecular::kTable ? "kTable" : "kNone");
}

namespace detail {

template <Model kModel, auto kSpec, class Pick>
constexpr auto with_diffuse(bool diffuse, Pick& pick) {
  return diffuse ? pick.template operator()<kModel, kSpec, true>()
                 : pick.template operator()<kModel, kSpec, false>();
}

// The lobe's kinds kKinds (at least one) for model kModel; a kind not listed takes the first.
template <Model kModel, auto kFirst, auto... kRest, class Specular, class Pick>
constexpr auto with_specular(Specular s, bool diffuse, Pick& pick) {
  if constexpr (sizeof...(kRest) == 0) {
    return with_diffuse<kModel, kFirst>(diffuse, pick);
  } else {
    return s == kFirst ? with_diffuse<kModel, kFirst>(diffuse, pick)
                       : with_specular<kModel, kRest...>(s, diffuse, pick);
  }
}

}  // namespace detail

// pick.template operator()<kModel, kSpec, kDiffuse>() for canonical(v), whose specular kind must
// be one of kKinds (the lobes a tier has kernels for) or none: a generic lambda
// []<Model M, auto S, bool D>() { return &kernel<M, S, D>; } gives the kernel's address.
template <auto... kKinds, class Specular, class Pick>
constexpr auto dispatch_over(Variant<Specular> v, Pick&& pick) {
  v = canonical(v);
  if (v.model == Model::kLambert)
    return detail::with_diffuse<Model::kLambert, Specular::kNone>(v.diffuse, pick);
  return v.model == Model::kPhong
             ? detail::with_specular<Model::kPhong, kKinds...>(v.specular, v.diffuse, pick)
             : detail::with_specular<Model::kBlinn, kKinds...>(v.specular, v.diffuse, pick);
}

// Every lobe of the key's kind.
template <class Pick>
constexpr auto dispatch(BakedVariant v, Pick&& pick) {
  return dispatch_over<BakedSpecular::kConstant, BakedSpecular::kTable>(v, pick);
}
template <class Pick>
constexpr auto dispatch(SampledVariant v, Pick&& pick) {
  return dispatch_over<SpecularKind::kConstant, SpecularKind::kSchlick, SpecularKind::kDielectric,
                       SpecularKind::kConductor>(v, pick);
}

}  // namespace spectrast::spectral
