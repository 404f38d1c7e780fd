// Texture addressing and filtering, independent of what a texel holds: a mip chain's shape, the
// glTF sampler state (wrap modes, magnification and minification filters), the level of detail
// of a pixel's footprint, and the taps (texel, weight) that a filtered lookup blends. The texel
// payloads (a spectrum's coefficients, a baked colour response) are blended by their owners with
// these weights, so one sampler serves every mode and tier.
//
// The rules are OpenGL 4.6's (section 8.14, "Texture Minification", and 8.14.2 for wrapping):
//   - lambda = log2(rho), rho the largest of |d(u W, v H)/dx| and |d(u W, v H)/dy| over the
//     pixel's screen axes (equation 8.7's scale factor without its optional approximation);
//   - lambda <= 0 magnifies (the magnification filter on level 0), lambda > 0 minifies;
//   - LINEAR takes the 2 x 2 texels around (u W - 1/2, v H - 1/2); NEAREST the one holding it;
//   - MIPMAP_NEAREST takes level round(lambda); MIPMAP_LINEAR blends floor(lambda) and the level
//     after it by its fraction (trilinear with LINEAR).
// glTF's texture coordinate (0, 0) is the image's first (top-left) texel; so is this one.
//
// Freestanding: no allocation, the taps are returned by value.
#pragma once

#include <cstdint>

namespace spectrast::spectral {

enum class TextureWrap : uint8_t { kRepeat, kClampToEdge, kMirroredRepeat };
enum class TextureFilter : uint8_t { kNearest, kLinear };
enum class MipFilter : uint8_t { kNone, kNearest, kLinear };  // kNone: level 0 only

struct TextureSampler {
  TextureWrap wrap_s = TextureWrap::kRepeat, wrap_t = TextureWrap::kRepeat;
  TextureFilter mag = TextureFilter::kLinear, min = TextureFilter::kLinear;
  MipFilter mip = MipFilter::kLinear;
};

// Up to 2^15 texels a side: 16 levels down to 1 x 1.
inline constexpr uint32_t kMaxTextureSide = 32768;
inline constexpr int kMaxTextureLevels = 16;

struct TextureLevel {
  uint32_t width = 0, height = 0;
  uint32_t first = 0;  // the index of its texel (0, 0) in the chain's texel array (row-major)
};

// A mip chain: level k is ceil(W / 2^k) x ceil(H / 2^k), down to 1 x 1.
struct TextureShape {
  int level_count = 0;
  TextureLevel level[kMaxTextureLevels];
  TextureSampler sampler;
  uint32_t texel_count = 0;  // of every level
};

// The chain's levels for a W x H image (1 <= W, H <= kMaxTextureSide), texels packed level
// after level; false when the size is out of range.
bool make_texture_shape(uint32_t width, uint32_t height, const TextureSampler& sampler,
                        TextureShape* out);

struct TextureTap {
  uint32_t texel;  // index into the chain's texels
  float weight;
};

// What one lookup blends: at most 2 levels of 2 x 2 texels. The weights sum to 1.
struct TextureFootprint {
  int count = 0;
  TextureTap tap[8];
};

// The level of detail lambda of a pixel whose texture coordinates change by (du/dx, dv/dx) and
// (du/dy, dv/dy) per pixel, for level 0's size.
float texture_lod(const TextureShape& shape, float dudx, float dvdx, float dudy, float dvdy);

// The taps of a lookup at (u, v) with level of detail lambda (a NaN u, v or lambda looks up
// texel (0, 0) of level 0: never an index outside the chain).
TextureFootprint texture_footprint(const TextureShape& shape, float u, float v, float lambda);

}  // namespace spectrast::spectral
