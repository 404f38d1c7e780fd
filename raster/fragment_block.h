// Fragments of one triangle for a block-shading shader (tile_renderer.h's shade_block), in
// structure-of-arrays form: the tile job writes each covered sample's barycentrics into its own
// lane, so the shader interpolates its attributes a vector of lanes at a time, with no gather.
#pragma once

#include <cstdint>

namespace spectrast::raster {

// Fragments a block-shading shader receives per call, at most.
inline constexpr int kFragmentBlock = 16;

struct FragmentBlock {
  uint32_t prim = 0;  // the submitted triangle every fragment lies in
  int count = 0;      // lanes [0, count) hold fragments
  // Perspective-correct barycentrics of the submitted triangle's vertices (through the clip
  // polygon's when the triangle is a piece of one), lane by lane.
  float bary[3][kFragmentBlock];
};

}  // namespace spectrast::raster
