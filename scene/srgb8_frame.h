// A frame as a display takes it: 8-bit sRGB (IEC 61966-2-1), three bytes a pixel, top row first.
#pragma once

#include <cstdint>

#include "scene/renderer.h"
#include "scene/scene.h"
#include "spectral/srgb8.h"

namespace spectrast::scene {

// The process's one table of sRGB decision levels (spectral/srgb8.h), made when first used.
const spectral::Srgb8Encoder& srgb8_encoder();

// The frame's linear display RGB (Frame::rgb) into out, converted to sRGB primaries first when
// the scene's colour space has others; exact (spectral/srgb8.h).
void encode_srgb8(const Scene& scene, const Frame& frame, uint8_t* out);

}  // namespace spectrast::scene
