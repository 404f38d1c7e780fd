// The frame plan: before a frame, decide from the scene what each material's shading needs and
// leave the rest out. Per material, the cheapest exact kernel (no specular code for a Lambert
// surface or a zero k_s; no Fresnel table for a constant k_s; no per-band loop in baked); only
// the spectral samples where some light has power; lines as explicit wavelengths. Kernels are
// template instantiations chosen per material. specialize = false sends every material through
// the general kernel, so the gain can be measured.
#pragma once

#include <cstdint>

#include "spectral/bake.h"
#include "spectral/bake_block.h"
#include "spectral/texture_kd.h"

namespace spectrast::spectral {

enum class Mode : uint8_t { kReference, kSampled, kBaked };

struct ModeSpec {
  Mode mode = Mode::kSampled;
  uint32_t bands = 16;  // sampled: 1 to 95
  double lo_nm = 360, hi_nm = 830;
};

inline constexpr uint32_t kMaxMaterials = 32;

using ReferenceKernel = Xyz (*)(const ShadingInput<double>&, const PreparedMaterial<double>&,
                                const PreparedLights<double>&, const PreparedSamples<double>&);
using SampledKernel = Xyz (*)(const ShadingInput<float>&, const PreparedMaterial<float>&,
                              const PreparedLights<float>&, const PreparedSamples<float>&);
using BakedKernel = Xyz (*)(const ShadingInput<float>&, const BakedMaterial&,
                            const PreparedLights<float>&);
using BakedBlockKernel = void (*)(const ShadingBlock&, const BakedMaterial&,
                                  const PreparedLights<float>&, XyzBlock*);

// What the plan decided for one material, in words the report prints.
struct MaterialDecision {
  Model declared_model;
  Model kernel_model;  // Lambert when the specular term is left out
  SpecularKind declared_specular;
  SpecularKind kernel_specular;
  bool diffuse;  // false when k_d = 0
  bool general;  // specialize was off
  // Sampled mode: the sums over the bands are done before the frame, as baked does on the native
  // grid (no Fresnel term, so the shading is linear in every spectrum and the per-light sums are
  // exact up to rounding): the frame runs baked's kernels on the bands' coefficients.
  bool band_sums_baked;
  bool textured;  // k_d from a texture (texture_kd.h)
};

enum class PlanError : uint8_t { kOk, kTooManyMaterials, kTooManyLights, kTooManyLines, kBadBands };
const char* to_string(PlanError error);

// Large (prepared spectra of every material): build it once before the frame, in static or
// heap storage on a host, never on a small stack.
class FramePlan {
 public:
  PlanError build(const Observer& observer, const Material* materials, uint32_t material_count,
                  const Light* lights, uint32_t light_count, const ModeSpec& mode, bool specialize);

  // Shades one point with material m (the plan's kernel for it). Any mode takes float input.
  Xyz shade(uint32_t m, const ShadingInput<float>& in) const;
  // Shades every point of a block with material m: baked's block kernels (bake_block.h) when
  // specialised and baked (in baked mode, or sampled with band_sums_baked), else shade() point
  // by point.
  void shade_block(uint32_t m, const ShadingBlock& in, XyzBlock* out) const;

  const ModeSpec& mode() const { return mode_; }
  uint32_t material_count() const { return material_count_; }
  const MaterialDecision& decision(uint32_t m) const { return decisions_[m]; }
  uint32_t sample_count() const { return samples_.count(); }      // shaded per point
  uint32_t samples_left_out() const { return samples_dropped_; }  // no light power there
  uint32_t line_count() const { return lines_; }
  const SpectralSamples& samples() const { return samples_; }

  // Per-sample radiance I_i of material m at one point (reference and sampled modes), written to
  // out[0 .. sample_count()); returns its XYZ. For spectral outputs. A textured material takes
  // its k_d from the footprint (required for one).
  Xyz shade_radiance(uint32_t m, const ShadingInput<float>& in, float* out,
                     const TextureFootprint* kd_footprint = nullptr) const;

  // Textured materials (decision(m).textured). shade_textured shades one point whose k_d is the
  // texture's over the footprint. Where the plan's kernel is baked (baked mode, sampled with
  // band_sums_baked), it blends texel responses that the host bakes before the first frame:
  // texel_response_floats(m) floats of storage it owns, filled by bake_texel_responses (in
  // parallel over texel ranges if it likes) and handed over by set_texel_responses.
  Xyz shade_textured(uint32_t m, const ShadingInput<float>& in, const TextureFootprint& f) const;
  bool needs_texel_responses(uint32_t m) const;
  size_t texel_response_floats(uint32_t m) const;
  void bake_texel_responses(uint32_t m, uint32_t first, uint32_t end, float* storage) const;
  void set_texel_responses(uint32_t m, const float* storage) { responses_[m] = storage; }
  const TextureLightGroups& texture_light_groups() const { return groups_; }

  // The prepared data, for the fixed-point plan (fixed/fixed_plan.h).
  const PreparedMaterial<double>& prepared_material(uint32_t m) const { return materials_d_[m]; }
  const PreparedLights<double>& prepared_lights() const { return lights_d_; }
  const PreparedSamples<double>& prepared_samples() const { return weights_d_; }
  const BakedMaterial& baked(uint32_t m) const { return baked_[m]; }

 private:
  ModeSpec mode_{};
  uint32_t material_count_ = 0;
  uint32_t samples_dropped_ = 0;
  uint32_t lines_ = 0;
  SpectralSamples samples_;
  MaterialDecision decisions_[kMaxMaterials];
  ReferenceKernel reference_kernels_[kMaxMaterials];
  SampledKernel sampled_kernels_[kMaxMaterials];
  BakedKernel baked_kernels_[kMaxMaterials];
  BakedBlockKernel baked_block_kernels_[kMaxMaterials] = {};  // nullptr: not specialised
  PreparedSamples<double> weights_d_;
  PreparedSamples<float> weights_f_;
  PreparedLights<double> lights_d_;
  PreparedLights<float> lights_f_;
  PreparedMaterial<double> materials_d_[kMaxMaterials];
  PreparedMaterial<float> materials_f_[kMaxMaterials];
  BakedMaterial baked_[kMaxMaterials];
  // Textures: each sample's uplift t (texture_kd.h), the lights' spectra and the responses.
  double t_d_[kMaxSamples];
  float t_f_[kMaxSamples];
  TextureLightGroups groups_;
  const float* responses_[kMaxMaterials] = {};
};

// The specialised kernels, by the decisions that select them.
template <class T>
Xyz (*spectral_kernel(Model model, SpecularKind specular,
                      bool diffuse))(const ShadingInput<T>&, const PreparedMaterial<T>&,
                                     const PreparedLights<T>&, const PreparedSamples<T>&);
BakedKernel baked_kernel(Model model, BakedSpecular specular, bool diffuse);
BakedBlockKernel baked_block_kernel(Model model, BakedSpecular specular, bool diffuse);

}  // namespace spectrast::spectral
