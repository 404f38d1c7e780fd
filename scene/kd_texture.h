// Reflectance textures for a scene: an 8-bit sRGB image (glTF's and MTL's colour textures)
// decoded to linear RGB by the sRGB transfer function (IEC 61966-2-1), times a linear factor
// (glTF's baseColorFactor), filtered down its mip chain with a 2 x 2 box (an odd level's last
// row and column repeat), and uplifted texel by texel to a sigmoid polynomial by the colour
// space's build-time table (spectral/rgb_uplift.h). Kept in the scene, which materials point into.
#pragma once

#include <string>
#include <vector>

#include "platform/image_decode.h"
#include "spectral/texture_kd.h"

namespace spectrast::scene {

struct Scene;

struct KdTexture {
  std::string name;  // where it came from: "FILE: images[N]", "scene.json: /materials/0/kd"
  uint32_t width = 0, height = 0;
  std::vector<float> coeff;  // 3 per texel, every level
  spectral::SpectralTexture texture;
};

// The image's linear RGB, 3 per texel, times factor[c].
std::vector<float> linear_rgb_of_srgb8(const platform::DecodedImage& image, const double factor[3]);

// A texture of the linear sRGB texels `rgb` (w x h, 3 each, every channel clamped to [0, 1]),
// stored in `scene`; its address is stable.
const spectral::SpectralTexture* add_kd_texture(Scene& scene, std::string name, uint32_t width,
                                                uint32_t height, const std::vector<float>& rgb,
                                                const spectral::TextureSampler& sampler);

}  // namespace spectrast::scene
