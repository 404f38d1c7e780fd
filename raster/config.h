// What a frame is rasterized with: viewport, samples, depth and culling state, and the capacities
// the arena is sized from before the frame.
#pragma once

#include <cstdint>

namespace spectrast::raster {

enum class DepthFunc : uint8_t { kLess, kLessEqual, kAlways };
enum class DepthFormat : uint8_t { kUnorm16, kFloat32 };
enum class CullMode : uint8_t { kNone, kBack, kFront };
// Winding as seen on the screen (y down): kCounterClockwise is OpenGL's default front face.
enum class FrontFace : uint8_t { kCounterClockwise, kClockwise };
enum class ShadingRate : uint8_t { kPerPixel, kPerSample };

struct RasterConfig {
  int32_t width = 320;   // 1 .. kMaxViewportPx
  int32_t height = 240;  // 1 .. kMaxViewportPx
  int32_t samples = 1;   // 1 or 4 (the standard D3D/Vulkan 4x pattern)
  ShadingRate shading_rate = ShadingRate::kPerPixel;

  DepthFunc depth_func = DepthFunc::kLess;
  bool depth_write = true;
  DepthFormat depth_format = DepthFormat::kFloat32;
  float depth_clear = 1.0f;

  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;

  // Capacities, fixed before the frame. Exceeding one drops the triangle and is counted in
  // FrameStats::dropped_capacity, never a crash.
  uint32_t max_vertices_per_submit = 1u << 16;
  uint32_t max_triangles = 1u << 16;  // after clipping (a clipped triangle makes up to 7)
  uint32_t max_clipped = 1u << 12;    // triangles that needed geometric clipping
  uint32_t bin_chunks = 1u << 14;     // chunks of kBinChunkEntries triangle references
  // Triangles go to a TriangleSink as they are set up (Rasterizer::begin_immediate), which draws
  // them at once: no setups or bins are kept, so max_triangles and bin_chunks may be 0, and
  // max_clipped is the clip polygons of one triangle at a time (1 is enough).
  bool immediate = false;
};

// The window orientation the rasterizer keeps (the sign of a triangle's doubled area, y down):
// +1 or -1, or 0 when nothing is culled.
inline int32_t kept_orientation(const RasterConfig& c) {
  const int32_t front = c.front_face == FrontFace::kClockwise ? 1 : -1;
  return c.cull == CullMode::kNone ? 0 : (c.cull == CullMode::kBack ? front : -front);
}

// Capacities for a scene of `triangles` triangles over `vertices` vertices drawn in one submit:
// room for every triangle to be clipped into two, and bins for a typical spread over the tiles
// (a host that runs out grows them and renders again; firmware sizes its arena from this).
inline void size_for_scene(RasterConfig& c, uint32_t vertices, uint32_t triangles,
                           int32_t tile_px) {
  const uint32_t tiles =
      uint32_t((c.width + tile_px - 1) / tile_px) * uint32_t((c.height + tile_px - 1) / tile_px);
  c.max_vertices_per_submit = vertices > 3 ? vertices : 3;
  c.max_triangles = 2 * triangles + 1024;
  c.max_clipped = (triangles < (1u << 16) ? triangles : (1u << 16)) + 16;
  c.bin_chunks = triangles / 8 + 4 * tiles + 1024;
}

// Why a config cannot be used; kOk when it can.
enum class ConfigError : uint8_t {
  kOk,
  kViewportSize,
  kSampleCount,
  kZeroCapacity,
  kArenaTooSmall,
};

const char* to_string(ConfigError error);

}  // namespace spectrast::raster
