// The firmware component's configuration for the sequence (sequence.h) that the host program,
// the Linux boards and the MPS2 images all render, so their frames can be compared bit for bit.
#pragma once

#include "runtime/renderer.h"

namespace spectrast::firmware {

inline runtime::RuntimeConfig sequence_config(const runtime::AssetPack& pack,
                                              runtime::OutputMode output,
                                              uint32_t strip_tile_rows = 1) {
  runtime::RuntimeConfig c;
  c.width = int32_t(pack.header().width);
  c.height = int32_t(pack.header().height);
  c.format = runtime::PixelFormat::kRgb565;
  c.output = output;
  c.strip_tile_rows = strip_tile_rows;
  c.max_instances = pack.mesh_count();  // one instance a mesh
  c.max_meshlets = 0;
  for (uint32_t m = 0; m < pack.mesh_count(); ++m)
    c.max_meshlets += pack.mesh(m).record->meshlet_count;
  // Room for any meshlet, clipped or not (renderer.h); a pass that runs out of setups or bin
  // chunks is drawn and the next takes over, the frame the same whatever the two (tested).
  c.setup_capacity = 992;
  c.bin_chunks = 96;
  c.max_clipped = 64;
  return c;
}

}  // namespace spectrast::firmware
