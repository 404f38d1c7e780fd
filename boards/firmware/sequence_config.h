// The firmware component's configuration for the sequence (sequence.h) that the host program,
// the Linux boards and the MPS2 images all render, so their frames can be compared bit for bit.
#pragma once

#include "runtime/renderer.h"

namespace spectrast::firmware {

// The strip height the sequence is measured with (docs/firmware.md's table: RAM against
// instructions); the frames are the same at every height (tested).
inline constexpr int32_t kSequenceStripRows = 64;

inline runtime::RuntimeConfig sequence_config(const runtime::AssetPack& pack,
                                              runtime::OutputMode output,
                                              int32_t strip_rows = kSequenceStripRows) {
  runtime::RuntimeConfig c;
  c.width = int32_t(pack.header().width);
  c.height = int32_t(pack.header().height);
  c.format = runtime::PixelFormat::kRgb565;
  c.output = output;
  c.strip_rows = strip_rows;
  c.max_instances = pack.mesh_count();  // one instance a mesh
  c.max_meshlets = 0;
  for (uint32_t m = 0; m < pack.mesh_count(); ++m)
    c.max_meshlets += pack.mesh(m).record->meshlet_count;
  return c;
}

}  // namespace spectrast::firmware
