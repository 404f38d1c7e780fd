// The animated sequence the firmware budget and the tests measure: over `frames` frames the
// camera makes one turn around the pack's target, at the pack's eye height, while each packed
// mesh, placed as in its scene, also turns about its own centre (mesh i about axis x when i is
// even, y when odd, twice per sequence). Built from + - * / only, so every target builds the
// same frame inputs bit for bit.
#pragma once

#include <cstdint>

#include "runtime/renderer.h"

namespace spectrast::firmware {

inline constexpr uint32_t kSequenceFrames = 36;
inline constexpr uint32_t kSequenceInstances = 8;

struct SequenceFrame {
  runtime::Instance instances[kSequenceInstances];
  runtime::LightState lights[runtime::kMaxPackLights];
  runtime::FrameInput input;
};

// Frame `frame` of `frames` for `pack` seen at width x height.
void sequence_frame(const runtime::AssetPack& pack, int32_t width, int32_t height, uint32_t frame,
                    uint32_t frames, SequenceFrame* out);

// sin and cos of 2 pi `turns` by their Taylor series (double, IEEE operations only): the same
// bits on every target, unlike libm's.
void sin_cos_turns(double turns, double* s, double* c);

}  // namespace spectrast::firmware

namespace spectrast::firmware {

// FNV-1a 64 of a frame's rows in order, without stride padding: what every program prints.
inline constexpr uint64_t kFrameHashOffset = 1469598103934665603ull;
inline uint64_t frame_hash(uint64_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

// A BandSink that hashes each strip's rows as it arrives (strips come top to bottom, so the
// result is the whole frame's hash) and, when `frame` is set, copies them there too.
struct HashingSink {
  uint64_t hash = kFrameHashOffset;
  uint8_t* frame = nullptr;
  int32_t frame_stride = 0;
  runtime::BandSink sink();
};

// Frame `index` of the sequence rendered by `r` (strips into `sink`, or the whole frame into
// `framebuffer`), its hash in `hash` (0 when hash is null: nothing but the frame is done).
runtime::FrameResult render_sequence_frame(runtime::Renderer& r, const runtime::AssetPack& pack,
                                           uint32_t index, uint8_t* framebuffer, uint64_t* hash);

}  // namespace spectrast::firmware
