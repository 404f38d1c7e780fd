#include "scene/srgb8_frame.h"

#include "spectral/color_space.h"

namespace spectrast::scene {

const spectral::Srgb8Encoder& srgb8_encoder() {
  static const spectral::Srgb8Encoder encoder;
  return encoder;
}

void encode_srgb8(const Scene& scene, const Frame& f, uint8_t* out) {
  const spectral::Srgb8Encoder& encode = srgb8_encoder();
  const size_t pixels = size_t(f.width) * f.height;
  if (scene.image.color_space == &spectral::kSrgb) {
    for (size_t i = 0; i < 3 * pixels; ++i) out[i] = encode(f.rgb[i]);
    return;
  }
  // Display RGB -> XYZ (undoing exposure too) -> sRGB, times exposure again.
  const spectral::Mat3 to_srgb = spectral::rgb_from_xyz(spectral::kSrgb) *
                                 spectral::rgb_from_xyz(*scene.image.color_space).inverse();
  for (size_t i = 0; i < pixels; ++i) {
    const spectral::Xyz c =
        to_srgb * spectral::Xyz{f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]};
    out[3 * i] = encode(float(c.x));
    out[3 * i + 1] = encode(float(c.y));
    out[3 * i + 2] = encode(float(c.z));
  }
}

}  // namespace spectrast::scene
