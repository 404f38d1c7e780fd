// How far a frame is from the reference rendering of the same scene: CIEDE2000 per pixel (mean,
// 95th percentile, max) and the relative error of XYZ, over the pixels either frame covers.
#pragma once

#include "scene/renderer.h"

namespace spectrast::verify {

struct FrameError {
  double mean_de = 0, p95_de = 0, max_de = 0;
  double xyz_rel = 0;  // sum |XYZ - XYZ_ref| / sum |XYZ_ref|
  size_t pixels = 0;
};

// Both frames need XYZ (RenderOptions::xyz) and primid. The Lab white is the scene's first
// light's chromaticity at the luminance of all lights together (a white patch lit by them).
FrameError frame_error(const scene::Scene& scene, const scene::Frame& frame,
                       const scene::Frame& reference);

}  // namespace spectrast::verify
