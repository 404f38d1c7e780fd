#include "scene/texture_parser.h"

#include "scene/kd_texture.h"
#include "scene/mesh_loader.h"

namespace spectrast::scene {

bool is_texture(const Json& j) {
  return j.is_object() && j.contains("texture");
}

const KdTexture& parse_kd_texture(const JsonReader& r, const Json& j, const std::string& p,
                                  const SpectrumParser& spectra, Scene& scene) {
  r.expect_keys(j, p, {"texture", "factor", "wrap"});
  const std::string q = child(p, "texture");
  const std::string file = spectra.resolve(r.string(j["texture"], q));
  double factor[3] = {1, 1, 1};
  if (j.contains("factor")) {
    const std::string f = child(p, "factor");
    if (!j["factor"].is_array() || j["factor"].size() != 3) r.fail(f, "expected [r, g, b], linear");
    for (size_t c = 0; c < 3; ++c) factor[c] = r.number_in(j["factor"][c], child(f, c), 0, 1);
  }
  spectral::TextureSampler sampler;
  if (j.contains("wrap")) {
    const std::string w = r.choice(j["wrap"], child(p, "wrap"), {"repeat", "clamp", "mirror"});
    sampler.wrap_s = sampler.wrap_t = w == "clamp"    ? spectral::TextureWrap::kClampToEdge
                                      : w == "mirror" ? spectral::TextureWrap::kMirroredRepeat
                                                      : spectral::TextureWrap::kRepeat;
  }
  add_kd_texture(scene, r.file() + ": " + q, file, read_mesh_file(file, "image", q, r), factor,
                 sampler);
  return scene.textures.back();
}

}  // namespace spectrast::scene
