// A frame as a display takes it: 8-bit sRGB (IEC 61966-2-1), three bytes a pixel, top row first.
#pragma once

#include <cstdint>

#include "scene/renderer.h"
#include "scene/scene.h"

namespace spectrast::scene {

// The frame's linear display RGB (Frame::rgb) into out, converted to sRGB primaries first when
// the scene's colour space has others; exact (spectral/srgb8.h).
void encode_srgb8(const Scene& scene, const Frame& frame, uint8_t* out);

}  // namespace spectrast::scene
