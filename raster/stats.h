// Counters of one frame: what went in, what was left out and why.
#pragma once

#include <cstdint>

namespace spectrast::raster {

struct FrameStats {
  uint32_t submitted = 0;         // triangles handed to submit_*
  uint32_t drawn = 0;             // set up whole (possibly as several clipped pieces) and binned
  uint32_t non_finite = 0;        // dropped: a NaN or infinite coordinate, or a bad index
  uint32_t outside = 0;           // dropped: wholly outside the view volume or viewport
  uint32_t culled = 0;            // dropped: back or front face, as configured
  uint32_t degenerate = 0;        // dropped: zero area after snapping to 1/256 pixel
  uint32_t clipped = 0;           // needed geometric clipping (near, far, w, guard band)
  uint32_t setups = 0;            // triangles set up for rasterization (after clipping)
  uint32_t wide_setups = 0;       // of those, stepped in 64 bits (see limits.h)
  uint32_t dropped_capacity = 0;  // dropped: a capacity of RasterConfig was exhausted
  uint32_t bin_entries = 0;       // triangle references written to tile bins
  uint32_t bin_chunks_used = 0;   // chunks of the bin pool those took

  bool complete() const { return dropped_capacity == 0; }
  FrameStats& operator+=(const FrameStats& o) {
    submitted += o.submitted, drawn += o.drawn, non_finite += o.non_finite, outside += o.outside;
    culled += o.culled, degenerate += o.degenerate, clipped += o.clipped, setups += o.setups;
    wide_setups += o.wide_setups, dropped_capacity += o.dropped_capacity;
    bin_entries += o.bin_entries, bin_chunks_used += o.bin_chunks_used;
    return *this;
  }
  // Every submitted triangle lands in exactly one of these.
  uint32_t accounted() const {
    return drawn + non_finite + outside + culled + degenerate + dropped_capacity;
  }
};

}  // namespace spectrast::raster
