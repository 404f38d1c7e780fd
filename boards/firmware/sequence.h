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

// The spectrum the re-bake check gives light 0: a warm ramp rising from blue to red, as an
// incandescent lamp's does, 0.25 + 0.75 (nm - 380) / 400 at each of the pack's samples (at least
// 0.05), made with + - * / only so every target makes the same values. spectra().sample_count
// values into out.
void rebake_spectrum(const runtime::AssetPack& pack, float* out);

// FNV-1a 64 of the bytes of every material's pair for `light` that r's frames take.
uint64_t light_pairs_hash(const runtime::Renderer& r, const runtime::AssetPack& pack,
                          uint32_t light);

}  // namespace spectrast::firmware
