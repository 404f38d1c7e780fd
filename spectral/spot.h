// A spot light's cone: the factor it puts on its point light's 1/r^2, KHR_lights_punctual's
// smooth falloff (the glTF 2.0 extension's reference implementation):
//
//   c      = cos(angle between the spot's axis and the direction from the light to the point)
//          = L . to_light, L the unit vector from the point to the light (to_light = -axis)
//   scale  = 1 / max(1e-3, cos(inner) - cos(outer)),  offset = -cos(outer) scale
//   t      = clamp(c scale + offset, 0, 1),            factor = t^2
//
// so the factor is 1 within the inner cone, 0 past the outer, and between them rises smoothly
// in cos. Written once for a point (float, double) and for lanes (lanes.h Floats), the same
// operations in the same order, so a lane is the point's bits.
#pragma once

#include "spectral/lanes.h"

namespace spectrast::spectral {

// The cone's constants from the cosines of its half angles (cos_inner > cos_outer >= 0).
struct SpotCone {
  double scale, offset;
};
inline SpotCone spot_cone(double cos_inner, double cos_outer) {
  const double width = cos_inner - cos_outer;
  const double scale = 1 / (width > 1e-3 ? width : 1e-3);
  return {scale, -cos_outer * scale};
}

template <class F, class S>
inline F spot_falloff(F c, S scale, S offset) {
  const F one = lanes::broadcast<F>(1.0f), zero = lanes::broadcast<F>(0.0f);
  F t = c * scale + offset;
  t = lanes::select(t > one, one, t);
  t = lanes::select(t > zero, t, zero);
  return t * t;
}

}  // namespace spectrast::spectral
