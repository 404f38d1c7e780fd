// The animated sequence the firmware budget and the tests measure: the pack's own animation
// (runtime/animation.h; scenes/mcu-sequence.json states it: 36 frames, the camera one turn about
// the target, the sphere two turns about x and the torus two about y).
#pragma once

#include <cstdint>

#include "boards/firmware/frame_hash.h"
#include "runtime/animation.h"
#include "runtime/renderer.h"

namespace spectrast::firmware {

inline constexpr uint32_t kSequenceFrames = 36;  // the sequence scene's "animation": "frames"

}  // namespace spectrast::firmware

namespace spectrast::firmware {

// A BandSink that hashes each strip's rows as it arrives (frame_hash.h): strips come top to
// bottom, so the result is the whole frame's hash.
struct HashingSink {
  uint64_t hash = kFnvOffset;
  runtime::BandSink sink();
};

// Frame `index` of the sequence rendered by `r` (strips into `sink`, or the whole frame into
// `framebuffer`), its hash in `hash` (0 when hash is null: nothing but the frame is done).
runtime::FrameResult render_sequence_frame(runtime::Renderer& r, const runtime::AssetPack& pack,
                                           uint32_t index, uint8_t* framebuffer, uint64_t* hash);

}  // namespace spectrast::firmware
