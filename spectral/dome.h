// A dome light: uniform radiance L from the half of the sky around a unit axis u (a hemisphere
// light's sky or ground, half of an ambient light), scaled as every light is so that a white
// Lambertian surface facing the dome's centre has luminance Y = irradiance: its power P = pi L.
//
// Diffuse, exact: the irradiance the dome puts on a surface of normal n is
//   E(n) = L integral over {w : u.w > 0, n.w > 0} of n.w dw = P (1 + n.u) / 2,
// the hemisphere light's closed form (the sky of a sphere seen from inside: for n = u the whole
// dome at pi L, for n = -u nothing, and linear in n.u between, since the half spaces' lune
// integrates to pi (1 + cos) / 2). It takes the collimated beam's place as cos_in (LightTerms).
//
// Specular, a stated approximation (its error against numerical integration on the sphere is
// in docs/accuracy.md, tests/spectral/dome_test.cpp): the lobe integrated over the dome,
//   (1 / pi) integral over the dome of k_s(n.w) lobe(w) dw ~ k_s(n.v) S vis,
// with the lobe taken whole around the mirror direction r = 2 (n.v) n - v:
//   Phong: lobe = cos^n of the angle between w and r, whose integral over the hemisphere about r
//          is 2 pi / (n + 1), so S = 2 / (n + 1);
//   Blinn: lobe = (n.h)^n for the half vector h; with dw = 4 (v.h) dh and v.h ~ n.v near the
//          peak, the integral is 4 (n.v) 2 pi / (n + 1), so S = 8 (n.v) / (n + 1);
//   vis:   the share of the lobe above the dome's horizon (s_d) and above the surface (s_n),
//          each a ramp in the sine of the mirror direction's elevation over that plane,
//          1/2 + 0.4 sqrt(m + 1) sin clamped to [0, 1], where the lobe is near a Gaussian of
//          variance 1 / (m + 1) (m = n for Phong, n / 4 for Blinn, whose lobe in w is twice as
//          wide as in h), cut by a plane: Phi of the elevation over sigma, whose slope at 0 is
//          1 / sqrt(2 pi) = 0.4. The two cuts are independent for perpendicular planes (s_d s_n)
//          and one cut for the same plane (min(s_d, s_n)): vis = s_d s_n + max(0, n.u) (min -
//          s_d s_n) takes the one and the other and goes linearly between;
//   k_s:   at the lobe's centre, incidence cosine n.v (fresnel_cos).
#pragma once

#include "spectral/geometry_terms.h"
#include "spectral/material.h"
#include "spectral/math.h"

namespace spectrast::spectral {

// A material's constants in its dome terms, worked out once per frame plan (PreparedMaterial,
// BakedMaterial) rather than per point.
struct DomeLobe {
  double ramp = 0.4;  // 0.4 sqrt(m + 1)
  double solid = 1;   // Phong's S, 2 / (n + 1); Blinn's is 4 (n.v) times it
};

inline DomeLobe dome_lobe(Model model, double shininess) {
  const double m = model == Model::kBlinn ? shininess / 4 : shininess;
  return {0.4 * sqrt_d(m + 1), 2 / (shininess + 1)};
}

template <Model kModel, class T>
inline LightTerms dome_terms(V3<T> n, V3<T> u, V3<T> v, const DomeLobe& lobe) {
  const T nu = dot(n, u);
  const T diffuse = (T(1) + nu) * T(0.5);
  if (!(diffuse > T(0))) return {0, 0, 0};
  const T nv = dot(n, v);
  if constexpr (kModel == Model::kLambert) {
    return {double(diffuse), 0, double(nv)};
  } else {
    if (!(nv > T(0))) return {double(diffuse), 0, 0};
    const V3<T> r = scale(n, T(2) * nv) - v;
    const double solid = kModel == Model::kPhong ? lobe.solid : 4 * double(nv) * lobe.solid;
    const double ramp = lobe.ramp;
    const auto share = [ramp](double sine) {
      const double s = 0.5 + ramp * sine;
      return s < 0 ? 0.0 : (s > 1 ? 1.0 : s);
    };
    const double to_dome = share(double(dot(r, u))), above = share(double(nv));
    const double both = to_dome * above, nearer = to_dome < above ? to_dome : above;
    const double parallel = nu > T(0) ? double(nu) : 0.0;
    return {double(diffuse), solid * (both + parallel * (nearer - both)), double(nv)};
  }
}

// The same from the shininess (its constants worked out here).
template <Model kModel, class T>
inline LightTerms dome_terms(V3<T> n, V3<T> u, V3<T> v, double shininess) {
  return dome_terms<kModel>(n, u, v, dome_lobe(kModel, shininess));
}

}  // namespace spectrast::spectral
