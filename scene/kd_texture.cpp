#include "scene/kd_texture.h"

#include <algorithm>
#include <cmath>

#include "platform/image_decode.h"
#include "scene/rgb_uplift_tables.h"
#include "scene/scene.h"

namespace spectrast::scene {
namespace {

// IEC 61966-2-1's decoding.
double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Level k + 1 of level k (w x h), 3 floats a texel.
std::vector<float> half_level(const std::vector<float>& in, uint32_t w, uint32_t h) {
  const uint32_t hw = (w + 1) / 2, hh = (h + 1) / 2;
  std::vector<float> out(size_t(hw) * hh * 3);
  for (uint32_t y = 0; y < hh; ++y) {
    const uint32_t y0 = 2 * y, y1 = 2 * y + 1 < h ? 2 * y + 1 : h - 1;
    for (uint32_t x = 0; x < hw; ++x) {
      const uint32_t x0 = 2 * x, x1 = 2 * x + 1 < w ? 2 * x + 1 : w - 1;
      for (int c = 0; c < 3; ++c) {
        const auto at = [&](uint32_t i, uint32_t j) { return in[3 * (size_t(j) * w + i) + c]; };
        out[3 * (size_t(y) * hw + x) + c] =
            0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
      }
    }
  }
  return out;
}

float stored(double c) {
  const double m = spectral::kMaxTextureCoefficient;
  return float(c > m ? m : (c < -m ? -m : c));
}

std::vector<float> linear_rgb_of_srgb8(const platform::DecodedImage& image,
                                       const double factor[3]) {
  float table[3][256];
  for (int v = 0; v < 256; ++v) {
    for (int c = 0; c < 3; ++c) table[c][v] = float(srgb_to_linear(v / 255.0) * factor[c]);
  }
  const size_t n = size_t(image.width) * image.height;
  std::vector<float> rgb(3 * n);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = table[c][image.rgba[4 * i + c]];
  }
  return rgb;
}

}  // namespace

const spectral::SpectralTexture* add_kd_texture(Scene& scene, const std::string& where,
                                                std::string name, const std::string& bytes,
                                                const double factor[3],
                                                const spectral::TextureSampler& sampler) {
  platform::DecodedImage image;
  const std::string why =
      platform::decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), &image);
  if (!why.empty()) throw SceneError(where + ": " + name + ": " + why);
  KdTexture& t = scene.textures.emplace_back();
  t.name = std::move(name);
  // decode_image keeps to the sizes a texture takes (kMaxImageSide is kMaxTextureSide).
  static_assert(platform::kMaxImageSide == spectral::kMaxTextureSide);
  spectral::make_texture_shape(image.width, image.height, sampler, &t.texture.shape);
  const std::vector<float> rgb = linear_rgb_of_srgb8(image, factor);
  const spectral::UpliftTable& table = *uplift_table(spectral::kSrgb);
  t.coeff.resize(size_t(3) * t.texture.shape.texel_count);
  std::vector<float> level = rgb;
  for (int k = 0; k < t.texture.shape.level_count; ++k) {
    const spectral::TextureLevel& l = t.texture.shape.level[k];
    if (k > 0)
      level = half_level(level, t.texture.shape.level[k - 1].width,
                         t.texture.shape.level[k - 1].height);
    for (size_t i = 0; i < size_t(l.width) * l.height; ++i) {
      const spectral::SigmoidPolynomial s =
          spectral::uplift(table, level[3 * i], level[3 * i + 1], level[3 * i + 2]);
      float* c = &t.coeff[3 * (l.first + i)];
      c[0] = stored(s.c0), c[1] = stored(s.c1), c[2] = stored(s.c2);
      t.peak_kd = std::max(t.peak_kd, spectral::sigmoid_polynomial_peak(c));
    }
  }
  t.texture.coeff = t.coeff.data();
  return &t.texture;
}

}  // namespace spectrast::scene
