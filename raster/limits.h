// The integer budget of the rasterizer: every bound that a shift or a 32/64-bit choice depends on.
//
// Coordinates. Window space is x right, y down, in pixels. After the viewport transform, vertices
// snap to 1/256 pixel (kSubpixelBits = 8): a coordinate is an int32 count of 1/256 pixels.
// Clipping keeps every snapped vertex inside the guard band |x|, |y| <= kGuardBandPx, so
//   |x_sub| <= kGuardBandPx * 256 = 2^21                                (22 bits with sign)
// and every sample position lies inside the viewport, 0 <= s < kMaxViewportPx * 256 = 2^20.
//
// Edge functions. For the directed edge v_i -> v_j, with d = v_j - v_i,
//   E(s) = A * (s.x - v_i.x) + B * (s.y - v_i.y),   A = -d.y, B = d.x
//   |A|, |B| <= 2^22  (two guard-band coordinates)
//   |s - v_i| <= 2^21 + 2^20 < 2^22
//   |E| <= 2 * 2^22 * 2^22 = 2^45                                       -> int64 (18 bits spare)
// The doubled triangle area obeys the same bound. Edge constants are therefore int64 everywhere.
//
// 32-bit steps. Inside a leaf block of kBlockPx x kBlockPx pixels that an edge crosses, the edge
// value is bounded by its variation over the block's sample rectangle:
//   |E| <= (|A| + |B|) * (kBlockPx * 256 + 2 * kMaxSampleOffsetSub)
// A triangle whose edges all satisfy (|A| + |B|) * kBlockSpanSub < 2^31 steps its partial blocks in
// int32; every other triangle steps them in int64. The choice is made per triangle at setup
// (TriangleSetup::fits_int32), so the budget is enforced at run time, not assumed.
//
// Table: largest edge extent (in pixels, |dx| + |dy|) that still steps a leaf block in 32 bits.
//
//   subpixel bits | 4x4 block | 8x8 block
//   --------------+-----------+----------
//         4       | 1 766 000 |  958 000
//         8       |     6 898 |    3 744    <- spectrast (4x4 blocks)
//        12       |        26 |       14
//   (2^31 / ((block + 0.75) * 4^bits): the 0.75 is the 4x MSAA pattern's reach, 2 * 6/16 px.)
//
// With pure 32-bit edge constants (no 64-bit at all, as on the smallest MCU rasterizers) the
// bound |E| <= 2 * R^2 < 2^31 allows a coordinate range R of 2^15 subpixels: 128 pixels at 8
// subpixel bits, 2048 pixels at 4. That is why the constants here are 64-bit.
#pragma once

#include <cstdint>

namespace spectrast::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int32_t kSubpixelOne = 1 << kSubpixelBits;  // 256 subpixels per pixel
inline constexpr int32_t kSubpixelHalf = kSubpixelOne / 2;   // pixel centres at i + 0.5

inline constexpr int32_t kMaxViewportPx = 4096;
inline constexpr int32_t kGuardBandPx = 8192;

inline constexpr int kBlockPx = 4;  // leaf block of the hierarchical tile traversal

// Largest |offset| of a sample from its pixel centre, in subpixels (the D3D 4x pattern: 6/16 px).
inline constexpr int32_t kMaxSampleOffsetSub = 96;
inline constexpr int64_t kBlockSpanSub = int64_t{kBlockPx} * kSubpixelOne + 2 * kMaxSampleOffsetSub;

#ifndef SPECTRAST_TILE_SIZE
#define SPECTRAST_TILE_SIZE 32
#endif
inline constexpr int kTilePx = SPECTRAST_TILE_SIZE;
// The namespace the Rasterizer lives in, named for the tile size (tile32): the library's size is
// fixed when it is built (its CMake target carries the definition), and code compiled with
// another size would read its structures at other offsets. With the size in the symbols' names,
// such code fails to link instead.
#define SPECTRAST_TILE_NAMESPACE_OF(size) SPECTRAST_TILE_NAMESPACE_PASTE(tile, size)
#define SPECTRAST_TILE_NAMESPACE_PASTE(a, b) a##b
#define SPECTRAST_TILE_NAMESPACE SPECTRAST_TILE_NAMESPACE_OF(SPECTRAST_TILE_SIZE)

static_assert(kTilePx >= 16 && kTilePx <= 64 && (kTilePx & (kTilePx - 1)) == 0,
              "tile size must be a power of two from 16 to 64");
static_assert(kTilePx % kBlockPx == 0, "tiles split into whole leaf blocks");

inline constexpr int64_t kMaxCoordSub = int64_t{kGuardBandPx} * kSubpixelOne;  // 2^21
inline constexpr int64_t kMaxEdgeDelta = 2 * kMaxCoordSub;                     // |A|, |B|
inline constexpr int64_t kMaxSampleDistance = kMaxCoordSub + int64_t{kMaxViewportPx} * kSubpixelOne;
inline constexpr int64_t kMaxEdgeValue = 2 * kMaxEdgeDelta * kMaxSampleDistance;

static_assert(kMaxCoordSub + 2 * kSubpixelOne < (int64_t{1} << 30),
              "snapped coordinates (guard band plus clamp margin) fit int32 with room for sums");
static_assert(kMaxEdgeValue < (int64_t{1} << 46), "edge values fit int64 with 17 bits spare");
static_assert(kMaxEdgeValue * 4 < INT64_MAX / 2, "stepping across a tile cannot overflow int64");

}  // namespace spectrast::raster
