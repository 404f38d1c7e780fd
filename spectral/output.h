// From absolute XYZ to what an output stores: linear RGB in a display's primaries (optionally
// Bradford-adapted from the scene's white to the display's white), times exposure; the sRGB
// transfer function for 8-bit outputs. XYZ outputs take the XYZ as it is, never adapted.
#pragma once

#include "spectral/color_space.h"

namespace spectrast::spectral {

struct OutputTransform {
  Mat3 rgb_from_xyz;  // adaptation, primaries and exposure folded together
  double exposure = 1;

  // scene_white: XYZ of the scene's reference white (any luminance), used only when adapt is set.
  static OutputTransform make(const RgbColorSpace& space, double exposure, bool adapt,
                              const Xyz& scene_white);
  Xyz rgb(const Xyz& xyz) const { return rgb_from_xyz * xyz; }  // linear, exposure applied
};

inline OutputTransform OutputTransform::make(const RgbColorSpace& space, double exposure,
                                             bool adapt, const Xyz& scene_white) {
  Mat3 m = spectral::rgb_from_xyz(space);
  if (adapt && scene_white.y > 0) {
    const Xyz display_white = xyz_of(space.white, scene_white.y);
    m = m * bradford(scene_white, display_white);
  }
  for (auto& row : m.m)
    for (double& v : row) v *= exposure;
  return {m, exposure};
}

}  // namespace spectrast::spectral
