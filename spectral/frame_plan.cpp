#include "spectral/frame_plan.h"

#include "spectral/variant.h"

namespace spectrast::spectral {
namespace {

// The reference's input: the point's geometry in double (a texture's k_d is set by the caller).
ShadingInput<double> in_double(const ShadingInput<float>& in) {
  return {{in.position.x, in.position.y, in.position.z},
          {in.normal.x, in.normal.y, in.normal.z},
          {in.eye.x, in.eye.y, in.eye.z}};
}

}  // namespace

template <class T>
Xyz (*spectral_kernel(Model model, SpecularKind specular,
                      bool diffuse))(const ShadingInput<T>&, const PreparedMaterial<T>&,
                                     const PreparedLights<T>&, const PreparedSamples<T>&) {
  return dispatch(SampledVariant{model, specular, diffuse},
                  []<Model kModel, SpecularKind kSpec, bool kDiffuse>() {
                    return &shade_spectral<T, kModel, kSpec, kDiffuse>;
                  });
}

template Xyz (*spectral_kernel<float>(Model, SpecularKind, bool))(const ShadingInput<float>&,
                                                                  const PreparedMaterial<float>&,
                                                                  const PreparedLights<float>&,
                                                                  const PreparedSamples<float>&);
template Xyz (*spectral_kernel<double>(Model, SpecularKind, bool))(const ShadingInput<double>&,
                                                                   const PreparedMaterial<double>&,
                                                                   const PreparedLights<double>&,
                                                                   const PreparedSamples<double>&);

// Baked kernels come in two shapes, one point (bake.h) and a block (bake_block.h), chosen alike.
BakedKernel baked_kernel(Model model, BakedSpecular specular, bool diffuse) {
  return dispatch(BakedVariant{model, specular, diffuse},
                  []<Model kModel, BakedSpecular kSpec, bool kDiffuse>() {
                    return &shade_baked<kModel, kSpec, kDiffuse>;
                  });
}

BakedBlockKernel baked_block_kernel(Model model, BakedSpecular specular, bool diffuse) {
  return dispatch(BakedVariant{model, specular, diffuse},
                  []<Model kModel, BakedSpecular kSpec, bool kDiffuse>() {
                    return &shade_baked_block<kModel, kSpec, kDiffuse>;
                  });
}

const char* to_string(PlanError error) {
  switch (error) {
    case PlanError::kOk:
      return "ok";
    case PlanError::kTooManyMaterials:
      return "more materials than the plan holds (32)";
    case PlanError::kTooManyLights:
      return "more lights than the plan holds (8)";
    case PlanError::kTooManyLines:
      return "more distinct line wavelengths than the plan holds (32)";
    case PlanError::kBadBands:
      return "bands must be 1 to 95 over a range inside 300-900 nm";
  }
  return "unknown";
}

PlanError FramePlan::build(const Observer& o, const Material* materials, uint32_t material_count,
                           const Light* lights, uint32_t light_count, const ModeSpec& mode,
                           bool specialize) {
  if (material_count > kMaxMaterials) return PlanError::kTooManyMaterials;
  if (light_count > kMaxLights) return PlanError::kTooManyLights;
  if (mode.mode == Mode::kSampled &&
      (mode.bands < 1 || mode.bands > kMaxBands || !(mode.lo_nm >= kMinWavelengthNm) ||
       !(mode.hi_nm <= kMaxWavelengthNm) || !(mode.lo_nm < mode.hi_nm))) {
    return PlanError::kBadBands;
  }
  mode_ = mode;
  material_count_ = material_count;

  // Samples: the native grid (reference, and baked, which integrates on it) or bands; then lines.
  samples_ = mode.mode == Mode::kSampled
                 ? SpectralSamples::bands(o, mode.bands, mode.lo_nm, mode.hi_nm)
                 : SpectralSamples::native_grid(o);
  lines_ = 0;
  for (uint32_t l = 0; l < light_count; ++l) {
    if (!samples_.add_lines_of(o, lights[l].spectrum)) return PlanError::kTooManyLines;
    lines_ += lights[l].spectrum.line_count();
  }
  // Only the samples where some light has power.
  bool keep[kMaxSamples];
  const uint32_t before = samples_.count();
  for (uint32_t i = 0; i < before; ++i) {
    keep[i] = false;
    for (uint32_t l = 0; l < light_count && !keep[i]; ++l) {
      keep[i] = lights[l].irradiance != 0 && samples_.light_value(lights[l].spectrum, i) != 0;
    }
  }
  samples_.compact(keep);
  samples_dropped_ = before - samples_.count();

  for (uint32_t i = 0; i < samples_.count(); ++i) {
    t_d_[i] = uplift_t(samples_[i].nm);
    t_f_[i] = float(t_d_[i]);
  }
  prepare_samples(samples_, &weights_d_);
  prepare_samples(samples_, &weights_f_);
  lights_d_.count = lights_f_.count = light_count;
  for (uint32_t l = 0; l < light_count; ++l) {
    prepare_light(o, samples_, lights[l], &lights_d_.light[l]);
    prepare_light(o, samples_, lights[l], &lights_f_.light[l]);
  }
  groups_ = group_light_spectra(lights_d_, samples_.count());
  for (uint32_t m = 0; m < material_count; ++m) {
    responses_[m] = nullptr;
    PreparedMaterial<double>& md = materials_d_[m];
    prepare_material(samples_, materials[m], &md);
    prepare_material(samples_, materials[m], &materials_f_[m]);
    MaterialDecision& d = decisions_[m];
    d.declared_model = materials[m].model;
    d.declared_specular = materials[m].ks.kind;
    d.kernel_specular = md.specular;
    d.kernel_model = md.specular == SpecularKind::kNone ? Model::kLambert : md.model;
    d.diffuse = md.has_diffuse;
    d.general = !specialize;
    d.textured = md.kd_texture != nullptr;
    d.band_sums_baked = mode.mode == Mode::kSampled && specialize &&
                        baked_specular_of(md.specular) != BakedSpecular::kTable;
    reference_kernels_[m] = specialize
                                ? spectral_kernel<double>(md.model, md.specular, md.has_diffuse)
                                : &shade_spectral_general<double>;
    sampled_kernels_[m] = specialize ? spectral_kernel<float>(md.model, md.specular, md.has_diffuse)
                                     : &shade_spectral_general<float>;
    baked_block_kernels_[m] = nullptr;
    if (mode.mode == Mode::kBaked || d.band_sums_baked) {  // on the plan's samples
      bake_material(md, lights_d_, weights_d_, &baked_[m]);
      baked_kernels_[m] = specialize ? baked_kernel(md.model, baked_[m].specular, md.has_diffuse)
                                     : &shade_baked_general;
      // The block kernels take the material's own k_d: a textured material shades its blocks a
      // point at a time.
      baked_block_kernels_[m] =
          specialize && !d.textured
              ? baked_block_kernel(md.model, baked_[m].specular, md.has_diffuse)
              : nullptr;
    }
  }
  return PlanError::kOk;
}

Xyz FramePlan::shade_radiance(uint32_t m, const ShadingInput<float>& in, float* out,
                              const TextureFootprint* kd_footprint) const {
  const PreparedSamples<double>& s = weights_d_;
  double radiance[kMaxSamples];
  ShadingInput<double> d = in_double(in);
  double kd[kMaxSamples];
  if (materials_d_[m].kd_texture != nullptr && kd_footprint != nullptr) {
    texture_kd<double>(*materials_d_[m].kd_texture, *kd_footprint, t_d_, s.count, kd);
    d.kd_samples = kd;
  }
  shade_spectral_radiance(d, materials_d_[m], lights_d_, materials_d_[m].specular, radiance);
  Xyz xyz;
  for (uint32_t i = 0; i < s.count; ++i) {
    out[i] = float(radiance[i]);
    xyz.x += radiance[i] * s.wx[i];
    xyz.y += radiance[i] * s.wy[i];
    xyz.z += radiance[i] * s.wz[i];
  }
  return xyz;
}

Xyz FramePlan::shade(uint32_t m, const ShadingInput<float>& in) const {
  switch (mode_.mode) {
    case Mode::kReference: {
      const ShadingInput<double> d = in_double(in);
      return reference_kernels_[m](d, materials_d_[m], lights_d_, weights_d_);
    }
    case Mode::kSampled:
      if (decisions_[m].band_sums_baked) return baked_kernels_[m](in, baked_[m], lights_f_);
      return sampled_kernels_[m](in, materials_f_[m], lights_f_, weights_f_);
    case Mode::kBaked:
      return baked_kernels_[m](in, baked_[m], lights_f_);
  }
  return {};
}

void FramePlan::shade_block(uint32_t m, const ShadingBlock& in, XyzBlock* out) const {
  if (baked_block_kernels_[m] != nullptr) {  // baked, or sampled with the bands' sums baked
    baked_block_kernels_[m](in, baked_[m], lights_f_, out);
    return;
  }
  for (int i = 0; i < in.count; ++i) {
    const Xyz xyz = shade(
        m, {{in.px[i], in.py[i], in.pz[i]}, {in.nx[i], in.ny[i], in.nz[i]}, {in.ex, in.ey, in.ez}});
    out->x[i] = float(xyz.x), out->y[i] = float(xyz.y), out->z[i] = float(xyz.z);
  }
}

bool FramePlan::needs_texel_responses(uint32_t m) const {
  return decisions_[m].textured && (mode_.mode == Mode::kBaked || decisions_[m].band_sums_baked);
}

size_t FramePlan::texel_response_floats(uint32_t m) const {
  if (!needs_texel_responses(m)) return 0;
  return size_t(3) * groups_.count * materials_d_[m].kd_texture->shape.texel_count;
}

void FramePlan::bake_texel_responses(uint32_t m, uint32_t first, uint32_t end,
                                     float* storage) const {
  spectral::bake_texel_responses(*materials_d_[m].kd_texture, first, end, lights_d_, weights_d_,
                                 t_d_, groups_, storage);
}

Xyz FramePlan::shade_textured(uint32_t m, const ShadingInput<float>& in,
                              const TextureFootprint& f) const {
  const SpectralTexture& tex = *materials_d_[m].kd_texture;
  if (mode_.mode == Mode::kReference) {
    double kd[kMaxSamples];
    texture_kd<double>(tex, f, t_d_, weights_d_.count, kd);
    ShadingInput<double> d = in_double(in);
    d.kd_samples = kd;
    return reference_kernels_[m](d, materials_d_[m], lights_d_, weights_d_);
  }
  ShadingInput<float> t = in;
  if (mode_.mode == Mode::kSampled && !decisions_[m].band_sums_baked) {
    float kd[kMaxSamples];
    texture_kd<float>(tex, f, t_f_, weights_f_.count, kd);
    t.kd_samples = kd;
    return sampled_kernels_[m](t, materials_f_[m], lights_f_, weights_f_);
  }
  if (responses_[m] == nullptr) return {};  // set_texel_responses was not called: no k_d
  float kd[3 * kMaxLights];
  texture_kd_per_light(responses_[m], groups_, lights_f_.count, f, kd);
  t.kd_per_light = kd;
  return baked_kernels_[m](t, baked_[m], lights_f_);
}

}  // namespace spectrast::spectral
