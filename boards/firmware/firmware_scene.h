// A scene baked into firmware at build time (tools/bake_firmware_scene.cpp writes the data):
// clip-space vertices and indices, the sRGB table of the display packer, and a shade_at() over
// the scene's fixed-point attributes, materials and lights (tables private to the generated
// file, in the formats of the tier it was baked for: exact, fast or microcontroller) that calls
// only the kernels this scene uses.
#pragma once

#include <cstdint>

#include "raster/cluster_cull.h"
#include "raster/vertex.h"
#include "spectral/fixed/kernels.h"

namespace spectrast::firmware {

namespace fx = spectral::fixed;

struct SceneInfo {
  int32_t width, height, samples;
  uint32_t vertex_count, triangle_count, material_count;
  uint32_t max_triangles, max_clipped, bin_chunks;  // measured on the host frame, plus headroom
};

extern const SceneInfo kScene;
extern uint8_t g_arena[];  // the rasterizer's memory, sized by the generator
extern const uint32_t kArenaBytes;
extern const raster::ClipVertex kClip[];
extern const uint32_t kIndices[];
// Back-face clusters (raster/cluster_cull.h): kClusterTriangles consecutive triangles each, and
// the matrix kClip was computed with, which the test derives the frame's view from.
extern const float kClipFromWorld[4][4];
extern const uint32_t kClusterTriangles;
extern const raster::ClusterBounds kClusters[];
extern const uint16_t kSrgbLut[4097];  // sRGB encode of linear i / 4096, in 1/65535
extern const uint16_t kQuant5[4097];   // kSrgbLut[i] as a 5-bit channel: q << 5 | k (pixel_pack.h)
extern const uint16_t kQuant6[4097];   // the same, 6 bits

// The colour of triangle `prim` at barycentrics b0, b1, b2 (a Fragment's, by value so they
// arrive in registers) as Q2.30 weights w (fx::bary_q30_inside): its attributes interpolated as
// the scene's fixed-point tier does (fx::interpolate, or fx::interpolate_fast for the fast tier),
// shaded by its material's kernel. One function, so the interpolation, the kernel and the scene's
// constants compile together (a call per fragment instead of three, measured in
// docs/performance.md). It writes the colour to `out`, the tile's sample itself (TileJob's
// shade_to), rather than returning it through a temporary the caller copies.
void shade_at(uint32_t prim, float b0, float b1, float b2, fx::Rgb24* out);
// shade_at's colour packed as RGB565 with the dither's round-up `round_up` (pixel_pack.h) and
// stored at `out`: one function, so the colour goes from the kernel to the table lookups in
// registers.
void shade_rgb565(uint32_t prim, float b0, float b1, float b2, uint32_t round_up, uint8_t* out);

}  // namespace spectrast::firmware
