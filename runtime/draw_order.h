// The order a frame's meshlets are drawn in: nearest first, so that a pixel covered by several
// meshlets is shaded once, by the nearest, and the farther ones end at its depth test (on a
// Cortex-M a shaded pixel costs over ten times a failed depth test). The depth test keeps the
// nearest fragment whatever the order; the order decides only between fragments of equal depth,
// where the first drawn stays, and it is the same on every target (single-precision products,
// sums and one conversion in a fixed order, ties kept in submission order).
//
// A meshlet's key is the least clip-space z of its bounding sphere: clip z grows with the
// distance along the view axis for perspective and orthographic projections alike, and needs no
// division and eight single-precision operations a meshlet (software ones on a Cortex-M3, which
// is why the box's eight corners are not used). The keys go into kDrawDepthBuckets buckets spread
// evenly over the frame's range of keys, and the meshlets are drawn bucket by bucket, each
// bucket's in submission order: a counting sort, stable, two passes over the meshlets whatever
// their order, where a comparison sort takes n log n comparisons (what each cost on the Cortex-M7
// is in docs/performance-log.md).
#pragma once

#include <cstdint>

#include "runtime/asset_format.h"

namespace spectrast::runtime {

inline constexpr uint32_t kDrawDepthBuckets = 64;

// A meshlet that may be drawn: its key, and instance << 24 | kLobeFree | meshlet of its mesh (the
// submission order).
inline constexpr uint32_t kLobeFree = 1u << 23;  // lobe_bound.h: the lobe is 0 at every pixel
inline constexpr uint32_t kDrawMeshletMask = kMaxMeshletsPerMesh - 1;
static_assert(kMaxMeshletsPerMesh <= kLobeFree, "the flag lies above every meshlet number");
struct DrawEntry {
  float depth;
  uint32_t meshlet;
};

// The keys' range.
struct DepthRange {
  float lo = 3.0e38f, hi = -3.0e38f;
  void add(float depth) {
    lo = depth < lo ? depth : lo;
    hi = depth > hi ? depth : hi;
  }
};

// entries [0, n) in submission order -> their meshlet fields, nearest bucket first, into order.
inline void sort_draw_order(const DrawEntry* entries, uint32_t n, const DepthRange& range,
                            uint32_t* order) {
  const float span = range.hi - range.lo;
  // Keys within [lo, hi] give (depth - lo) * scale in [0, kDrawDepthBuckets] (the top clamped).
  const float scale = span > 0 ? float(kDrawDepthBuckets) / span : 0.0f;
  // Written so that no key converts out of range (undefined): a NaN or infinite key, which only
  // a camera matrix of such values makes, lands in the first or last bucket.
  const auto bucket = [&](float depth) -> uint32_t {
    if (!(depth > range.lo)) return 0;
    const float t = (depth - range.lo) * scale;
    return t < float(kDrawDepthBuckets) ? uint32_t(t) : kDrawDepthBuckets - 1;
  };
  uint32_t first[kDrawDepthBuckets + 1] = {};
  for (uint32_t i = 0; i < n; ++i) ++first[bucket(entries[i].depth) + 1];
  for (uint32_t b = 1; b <= kDrawDepthBuckets; ++b) first[b] += first[b - 1];
  for (uint32_t i = 0; i < n; ++i) order[first[bucket(entries[i].depth)]++] = entries[i].meshlet;
}

}  // namespace spectrast::runtime
