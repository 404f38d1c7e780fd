#include "scene/gltf_materials.h"

#include <algorithm>
#include <cmath>

#include "platform/color_difference.h"
#include "scene/kd_texture.h"
#include "scene/rgb_uplift_fit.h"

namespace spectrast::scene {
namespace {

// The metal of Au, Ag, Cu, Al whose normal-incidence reflectance ((n - 1)^2 + k^2) /
// ((n + 1)^2 + k^2) looks nearest `base` (linear sRGB) under D65.
std::string nearest_metal(const platform::SpectralLibrary& lib, const double base[3]) {
  const UpliftFit d65(lib.observer(), spectral::Spectrum::table(lib.find("CIE-D65")->view()),
                      spectral::kSrgb);
  const spectral::Xyz want = d65.xyz_of_rgb(base);
  std::string best;
  double best_de = 1e300;
  for (const char* metal : {"Au", "Ag", "Cu", "Al"}) {
    const platform::MetalConstants* m = lib.metal(metal);
    const spectral::Spectrum n = spectral::Spectrum::table(m->n.view());
    const spectral::Spectrum k = spectral::Spectrum::table(m->k.view());
    const spectral::Xyz got = d65.xyz_of([&](double nm) {
      const double a = n.at(nm), b = k.at(nm);
      return ((a - 1) * (a - 1) + b * b) / ((a + 1) * (a + 1) + b * b);
    });
    const double de = platform::delta_e2000(want, got, d65.white());
    if (de < best_de) best_de = de, best = metal;
  }
  return best;
}

}  // namespace

bool gltf_masked_out(const GltfMaterial& g) {
  return g.alpha_mode == "MASK" && !g.base_color_texture && g.base_color[3] < g.alpha_cutoff;
}

double blinn_exponent_of_roughness(double roughness) {
  const double alpha = roughness * roughness;
  const double n = alpha > 0 ? 2 / (alpha * alpha) - 2 : 1e300;
  return std::clamp(n, 1.0, 10000.0);
}

void note_gltf_material(const GltfMaterial& g, const std::string& file,
                        std::vector<std::string>* notes) {
  const std::string who = file + ": material \"" + g.name + "\"";
  if (g.base_color_texture && g.metallic >= 0.5)
    notes->push_back(who + ": its base colour texture is not applied (a metal's k_d is 0)");
  if (g.alpha_mode == "BLEND") notes->push_back(who + ": alpha mode BLEND: drawn opaque");
  if (g.alpha_mode == "MASK" && g.base_color_texture)
    notes->push_back(who + ": alpha mode MASK: its texture's alpha is not applied");
  if (g.double_sided) notes->push_back(who + ": double-sided: drawn with back faces culled");
}

spectral::Material material_from_gltf(const GltfMaterial& g, const SpectrumParser& spectra,
                                      const platform::SpectralLibrary& lib, const std::string& path,
                                      const std::string& file, Scene& scene) {
  const std::string who = "glTF material \"" + g.name + "\"";
  spectral::Material m;
  m.model = spectral::Model::kBlinn;
  m.shininess = blinn_exponent_of_roughness(g.roughness);
  if (g.metallic >= 0.5) {
    const std::string metal = g.metal.empty() ? nearest_metal(lib, g.base_color) : g.metal;
    const platform::MetalConstants* c = lib.metal(metal);
    if (c == nullptr)
      throw SceneError(path + ": " + who + ": extras.spectrast_metal \"" + metal +
                       "\" is not one of Au, Ag, Cu, Al");
    m.kd = spectral::Spectrum::constant(0);
    m.ks = {spectral::SpecularKind::kConductor, spectral::Spectrum::table(c->n.view()),
            spectral::Spectrum::table(c->k.view())};
    return m;
  }
  double kd[3];
  for (int c = 0; c < 3; ++c) kd[c] = g.base_color[c] * (1 - kGltfDielectricF0);
  m.kd = spectra.colour(spectral::kSrgb, kd, SpectrumUse::kReflectance, path);
  if (g.base_color_texture) {
    const GltfTexture& t = g.base_texture;
    m.kd_texture = add_kd_texture(scene, path, file + ": " + t.image, t.bytes, kd, t.sampler);
  }
  m.ks = {spectral::SpecularKind::kSchlick, spectral::Spectrum::constant(kGltfDielectricF0), {}};
  return m;
}

}  // namespace spectrast::scene
