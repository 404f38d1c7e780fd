// Vertex inputs of the two entries, and what a covered sample hands to the shader.
#pragma once

#include <cstdint>

namespace spectrast::raster {

// Clip space, as a vertex stage produces it: visible when -w <= x, y <= w and 0 <= z <= w
// (the zero-to-one depth range of Direct3D, Vulkan and GLM_FORCE_DEPTH_ZERO_TO_ONE); +y is up.
struct ClipVertex {
  float x, y, z, w;
};

// Window space: x right and y down in pixels, z depth in [0, 1]. Fed to the rasterizer unchanged.
struct WindowVertex {
  float x, y, z;
};

// A covered pixel (or sample, when shading per sample) as the shader sees it.
struct Fragment {
  int32_t x, y;    // pixel
  uint32_t prim;   // index of the submitted triangle (prim_base + triangle number)
  float bary[3];   // perspective-correct barycentrics of the submitted triangle's three vertices
  float depth;     // window-space depth in [0, 1]
  uint8_t sample;  // sample index when shading per sample, else 0
};

}  // namespace spectrast::raster
