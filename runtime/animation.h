// The scene's animation as a pack carries it (PackHeader::animation_frames and orbit_turns,
// MeshRecord::spin_axis and spin_turns): frame i of n puts the camera at the pack's eye turned
// by orbit_turns * i / n about the vertical through the target, and each mesh, placed as in its
// scene, turned by spin_turns * i / n about its axis through its bounding sphere's centre. Built
// from + - * / only (sin and cos by their Taylor series), so every target makes the same frame
// inputs bit for bit: the firmware images, the Linux boards and the simulator play the same
// frames.
#pragma once

#include <cstdint>

#include "runtime/asset_pack.h"
#include "runtime/frame_input.h"

namespace spectrast::runtime {

inline constexpr uint32_t kAnimatedInstances = 8;  // meshes past these are not drawn

struct AnimationFrame {
  Instance instances[kAnimatedInstances];
  LightState lights[kMaxPackLights];
  FrameInput input;  // points into the arrays above
};

// Frame `frame` (taken modulo the pack's frame count) seen at width x height. `out` must stay
// where it is while its input is used.
void animation_frame(const AssetPack& pack, int32_t width, int32_t height, uint32_t frame,
                     AnimationFrame* out);

// sin and cos of 2 pi `turns` by their Taylor series about the nearest whole turn (double,
// IEEE operations only): the same bits on every target, unlike libm's.
void sin_cos_turns(double turns, double* s, double* c);

}  // namespace spectrast::runtime
