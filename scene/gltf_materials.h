// glTF 2.0 metallic-roughness materials (gltf_loader.h's GltfMaterial) as the seed's models, by
// these rules:
//   - the model is Blinn, its exponent n = 2 / alpha^2 - 2 with glTF's alpha = roughness^2 (the
//     Beckmann-to-Blinn-Phong correspondence of Walter et al. 2007, "Microfacet Models for
//     Refraction through Rough Surfaces", section 5.2), clamped to [1, 10000];
//   - metallic below 0.5: a dielectric, k_s Schlick with F0 = 0.04 (glTF's dielectric F0) and
//     k_d the base colour (linear sRGB, uplifted: rgb_uplift_fit.h) times 1 - F0, so that a
//     grey's k_d plus k_s stays at most 1 (a saturated colour's uplifted spectrum nears 1 at an
//     end of 360-830 nm, where the observer hardly sees, and may pass it there; the file's
//     materials are not held to the scene format's energy check); with a base colour texture, k_d
//     is the texture (kd_texture.h: sRGB decoded, times the factor and 1 - F0, uplifted per texel);
//   - metallic 0.5 or more: a conductor with exact Fresnel and k_d = 0, its metal the material's
//     extras.spectrast_metal ("Au", "Ag", "Cu" or "Al"), else the one of the four whose colour at
//     normal incidence under D65 is nearest the base colour (CIEDE2000).
// What a rule leaves out (a metal's base colour texture, blending, two-sided drawing, a texture's
// alpha) is named in a note;
// alpha mode MASK is applied to the base colour factor's alpha (gltf_masked_out).
#pragma once

#include <string>
#include <vector>

#include "scene/gltf_loader.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

inline constexpr double kGltfDielectricF0 = 0.04;

double blinn_exponent_of_roughness(double roughness);

// alpha mode MASK without a texture: the factor's alpha below the cutoff hides every pixel, so the
// material's triangles are not drawn at all (glTF 2.0 section 3.9.5).
bool gltf_masked_out(const GltfMaterial& m);

// `path` names the scene's place in errors, `file` the glTF file; a texture is kept in `scene`.
spectral::Material material_from_gltf(const GltfMaterial& m, const SpectrumParser& spectra,
                                      const platform::SpectralLibrary& lib, const std::string& path,
                                      const std::string& file, Scene& scene);

// What the rules leave out of material m, one note each (`file` names the glTF file).
void note_gltf_material(const GltfMaterial& m, const std::string& file,
                        std::vector<std::string>* notes);

}  // namespace spectrast::scene
