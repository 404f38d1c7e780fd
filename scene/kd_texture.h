// Reflectance textures for a scene: an 8-bit sRGB image (glTF's and MTL's colour textures)
// decoded to linear RGB by the sRGB transfer function (IEC 61966-2-1), times a linear factor
// (glTF's baseColorFactor), filtered down its mip chain with a 2 x 2 box (an odd level's last
// row and column repeat), and uplifted texel by texel to a sigmoid polynomial by the colour
// space's build-time table (spectral/rgb_uplift.h). Kept in the scene, which materials point into.
#pragma once

#include <string>
#include <vector>

#include "spectral/texture_kd.h"

namespace spectrast::scene {

struct Scene;

struct KdTexture {
  std::string name;          // where it came from: "FILE: images[N]", a PNG's path
  std::vector<float> coeff;  // 3 per texel, every level
  double peak_kd = 0;        // the largest k_d of any texel at any wavelength of 360-830 nm
  spectral::SpectralTexture texture;
};

// The texture of an image file's bytes (PNG or JPEG, 8-bit sRGB) times `factor` (linear, per
// channel), kept in `scene` (its KdTexture the last of scene.textures) at a stable address. A
// SceneError "where: name: why" when the bytes do
// not decode.
const spectral::SpectralTexture* add_kd_texture(Scene& scene, const std::string& where,
                                                std::string name, const std::string& bytes,
                                                const double factor[3],
                                                const spectral::TextureSampler& sampler);

}  // namespace spectrast::scene
