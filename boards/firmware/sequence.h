// The animated sequence the firmware budget and the tests measure: over `frames` frames the
// camera makes one turn around the pack's target, at the pack's eye height, while each packed
// mesh, placed as in its scene, also turns about its own centre (mesh i about axis x when i is
// even, y when odd, twice per sequence). Either motion can be left out (Motion): the simulator's
// and the boards' --orbit is the camera's alone. Built from + - * / only, so every target builds
// the same frame inputs bit for bit.
#pragma once

#include <cstdint>

#include "boards/firmware/frame_hash.h"
#include "runtime/renderer.h"

namespace spectrast::firmware {

inline constexpr uint32_t kSequenceFrames = 36;
inline constexpr uint32_t kSequenceInstances = 8;

struct SequenceFrame {
  runtime::Instance instances[kSequenceInstances];
  runtime::LightState lights[runtime::kMaxPackLights];
  runtime::FrameInput input;
};

struct Motion {
  bool orbit = true;  // the camera turns about the target
  bool spin = true;   // each mesh turns about its centre
};

// Frame `frame` of `frames` for `pack` seen at width x height.
void sequence_frame(const runtime::AssetPack& pack, int32_t width, int32_t height, uint32_t frame,
                    uint32_t frames, SequenceFrame* out, Motion motion = {});

// sin and cos of 2 pi `turns` by their Taylor series (double, IEEE operations only): the same
// bits on every target, unlike libm's.
void sin_cos_turns(double turns, double* s, double* c);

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
