// What a strip hands the strip below it for the meshlets that reach across their boundary: the
// meshlet's snapped vertices and the mask of its triangles that reach the rows below
// (raster::Rasterizer::submit_snapped_strip). The strip below then neither snaps the meshlet's
// vertices again nor tests the triangles that lie wholly above it (the sequence's frame 1 in
// strips of 64 rows: 371 meshlet submissions for 254 meshlets). The pictures are the same bits
// either way, since the same triangles reach the sink in the same order; only the stats'
// submitted, outside and culled counts shrink by the tests not made.
//
// A fixed pool of slots, taken by a meshlet's draw entry in the first strip it reaches and
// returned in the last; a meshlet that finds no slot free is drawn as before, snapped again in
// each strip. So the pool's size trades RAM (1,040 bytes a slot) against instructions, never
// against the picture.
#pragma once

#include <cstdint>

#include "raster/rasterizer.h"
#include "raster/setup.h"
#include "runtime/asset_format.h"

namespace spectrast::runtime {

struct CarriedMeshlet {
  raster::SnappedVertex vertices[kMeshletVertices];
  raster::Rasterizer::TriangleMask reach_below;  // its triangles the next strip takes
};
static_assert(kMeshletTriangles <= raster::Rasterizer::kMaskTriangles, "a mask bit per triangle");

class StripCarry {
 public:
  static constexpr uint8_t kNone = 0xff;
  static constexpr uint32_t kMaxSlots = kNone;  // slot numbers fit a byte, kNone apart

  // slots[slot_count]; free_list[slot_count]; slot_of[entries]: a draw entry's slot.
  void bind(CarriedMeshlet* slots, uint8_t* free_list, uint8_t* slot_of, uint32_t slot_count) {
    slots_ = slots;
    free_list_ = free_list;
    slot_of_ = slot_of;
    slot_count_ = slot_count;
  }

  // Each frame, before its first strip: no entry holds a slot.
  void reset(uint32_t entries) {
    for (uint32_t d = 0; d < entries; ++d) slot_of_[d] = kNone;
    for (uint32_t s = 0; s < slot_count_; ++s) free_list_[s] = uint8_t(s);
    free_count_ = slot_count_;
  }

  // The slot entry d carried from the strip above, or null.
  CarriedMeshlet* carried(uint32_t d) const {
    return slot_of_[d] == kNone ? nullptr : &slots_[slot_of_[d]];
  }

  // A free slot for entry d, or null when every slot is taken.
  CarriedMeshlet* take(uint32_t d) {
    if (free_count_ == 0) return nullptr;
    slot_of_[d] = free_list_[--free_count_];
    return &slots_[slot_of_[d]];
  }

  void release(uint32_t d) {
    free_list_[free_count_++] = slot_of_[d];
    slot_of_[d] = kNone;
  }

 private:
  CarriedMeshlet* slots_ = nullptr;
  uint8_t* free_list_ = nullptr;
  uint8_t* slot_of_ = nullptr;
  uint32_t slot_count_ = 0, free_count_ = 0;
};

}  // namespace spectrast::runtime
