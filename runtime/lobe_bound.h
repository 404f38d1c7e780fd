// Whether a meshlet's specular lobe is 0 at every pixel it can shade, for every light: then its
// pixels take the material's kernel without the lobe (its diffuse term alone, or black for a
// metal), which gives the same bits without the lobe's arithmetic (V's normalisation, Blinn's
// half vector and its cosine, Phong's reflection). Decided once a frame per meshlet that is not
// culled, in single precision, from bounds on where the vectors a pixel is shaded with can lie
// (angles on the unit sphere, each bound an upper one):
//
//   N  the meshlet's shading-normal cone (MeshletRecord::normal_axis, normal_spread = alpha): a
//      pixel's normal is a convex combination of the vertex normals, and so within the cone
//      while alpha < pi/2 (N.axis >= sum w_k |n_k| cos alpha >= |N| cos alpha).
//   V  from a point of the bounding sphere (centre c, radius r) to the eye e: within
//      beta = asin(r / |e - c|) of v0 = (e - c) / |e - c|; the eye inside the sphere bounds
//      nothing.
//   L  a directional light's one direction (beta_l = 0); a point light's as V's, about its
//      position p.
//   Blinn  H = (L + V) / |L + V| turns by at most |dV| / |L + V| = |dV| / (2 cos(psi / 2)) as V
//      turns (and so for L), psi = angle(L, V) <= psi_max = psi0 + beta + beta_l: within
//      gamma = (beta + beta_l) / (2 cos(psi_max / 2)) of h0 = (L0 + v0) / |L0 + v0|, for
//      psi_max below pi - 0.1. Dark when angle(axis, h0) - alpha - gamma >= theta_lo + margin.
//   Phong  R = 2 (N.L) N - L turns by 2 alpha with N and beta_l with L, from
//      R0 = 2 (axis.L0) axis - L0: dark when angle(R0, v0) - 2 alpha - beta_l - beta >=
//      theta_lo + margin.
//   Either model: no term at all where N.L <= 0, at every pixel when angle(axis, L0) - alpha -
//      beta_l >= pi/2 + margin.
//   theta_lo = acos(lo), lo the cos^n table's lower end (power_table.h): at or below it the
//      kernels' lobe is 0.
//   margin kLobeMargin = 1e-3 rad: the pack check's cone tolerance (kConeToleranceRad, 1e-4),
//      the interpolated normal's rounding (3 in 2^15, 1e-4), the kernels' cosines (within 2e-8)
//      and the fixed-point eye, light and positions (below 1e-5 rad at any distance past r), and
//      this single-precision arithmetic (a few 1e-7 rad), with room to spare.
//
// A wrong "dark" would drop a highlight, so every path that cannot bound says "not dark":
// tests/runtime/lobe_bound_test.cpp checks against the fixed-point kernels' own lobe at random
// points of random meshlets, and the sequence's frames are the same with and without it.
#pragma once

#include <cstdint>

#include "runtime/asset_format.h"
#include "spectral/material.h"

namespace spectrast::runtime {

inline constexpr float kHalfPi = 1.57079633f;
inline constexpr float kConeToleranceRad = 1e-4f;
inline constexpr float kLobeMargin = 1e-3f;

// A frame's view of an instance, in its mesh's grid space (where the kernels shade): the eye,
// and each light's unit direction to it (directional) or position (point).
struct LobeView {
  spectral::Model model;
  float theta_lo;  // acos(lo) of the material's cos^n table
  float eye[3];
  uint32_t light_count;
  struct Light {
    bool point;
    float v[3];
  } light[kMaxPackLights];
};

// The meshlet's bounding sphere in grid space (centre, radius) and its normal cone.
bool lobe_is_dark(const LobeView& view, const float centre[3], float radius,
                  const MeshletRecord& meshlet);

}  // namespace spectrast::runtime
