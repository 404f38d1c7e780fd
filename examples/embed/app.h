// The example firmware's application, the part a product writes around the firmware component:
// it opens the asset pack, gives the renderer its memory, drives a panel driver with the strips,
// and moves the camera. The same source runs on the board (mps2_main.cpp) and on a desktop
// (host_main.cpp), and prints the same frame checksums on both for the same vertex stage.
#pragma once

#include <cstdint>

#include "runtime/renderer.h"

namespace example {

// Renders `frames` frames of the pack, the camera turning about the pack's target, printing one
// line a frame through `print`. Returns 0, or 1 after printing what went wrong. `stage`: the
// core's own vertex stage by default (float with an FPU, fixed point without); a desktop can run
// the other to check a board without an FPU against it.
int run_app(const uint8_t* pack, uint32_t pack_bytes, uint32_t frames, void (*print)(const char*),
            spectrast::runtime::VertexStage stage = spectrast::runtime::kNativeVertexStage);

}  // namespace example
