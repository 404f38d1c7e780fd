// A textured fragment's texture coordinates and their screen derivatives, as the shaders take
// them, and the footprint of its lookup (spectral/texture.h).
//
// The derivatives are analytic, not finite differences over a quad: a triangle's clip-space
// (x, y, w) columns form the matrix M of Olano and Greer's 2D homogeneous rasterization (1997,
// "Triangle Scan Conversion using 2D Homogeneous Coordinates"), whose inverse's rows are the
// edge functions E_k(X, Y) = a_k X + b_k Y + c_k, the perspective-correct barycentrics being
// E_k / sum E. M E = (X, Y, 1) gives sum E = 1 / sum_k b_k w_k at a fragment with barycentrics
// b_k, and so
//   du/dX = (sum_k b_k w_k) sum_k a_k (u_k - u),
// valid for vertices behind the eye as well (clipped triangles keep their plane). Pixels are
// X = 2 x / W - 1 and Y = 1 - 2 y / H in normalised device coordinates.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "raster/vertex.h"
#include "spectral/texture.h"

namespace spectrast::scene::shading {

struct TriangleTexcoords {
  glm::vec2 uv[3];
  float w[3];
  float dx[3], dy[3];    // dE_k/dx and dE_k/dy per pixel
  bool has_derivatives;  // false for a degenerate M: the lookup magnifies
};

// From clip-space vertices (or window vertices with w = 1 and pixel_scale 1, the screen camera),
// `pixel_scale` being dX/dx and dY/dy.
inline TriangleTexcoords triangle_texcoords(const float x[3], const float y[3], const float w[3],
                                            const glm::vec2 uv[3], float pixel_scale_x,
                                            float pixel_scale_y) {
  TriangleTexcoords t;
  const glm::dmat3 m(glm::dvec3(x[0], y[0], w[0]), glm::dvec3(x[1], y[1], w[1]),
                     glm::dvec3(x[2], y[2], w[2]));  // columns: the vertices
  const double det = glm::determinant(m);
  t.has_derivatives = det != 0 && det - det == 0;
  const glm::dmat3 inv = t.has_derivatives ? glm::inverse(m) : glm::dmat3(0.0);
  for (int k = 0; k < 3; ++k) {
    t.uv[k] = uv[k];
    t.w[k] = w[k];
    // Row k of the inverse (glm is column-major: inv[column][row]).
    t.dx[k] = float(inv[0][k] * pixel_scale_x);
    t.dy[k] = float(inv[1][k] * pixel_scale_y);
  }
  return t;
}

struct TexcoordsAt {
  glm::vec2 uv, ddx, ddy;  // (u, v) and its change per pixel along x and y
};

// The texture coordinates at barycentrics b and their derivatives (zero without derivatives).
inline TexcoordsAt texcoords_at(const TriangleTexcoords& t, const float b[3]) {
  TexcoordsAt a{b[0] * t.uv[0] + b[1] * t.uv[1] + b[2] * t.uv[2], glm::vec2(0), glm::vec2(0)};
  if (!t.has_derivatives) return a;
  const float s = b[0] * t.w[0] + b[1] * t.w[1] + b[2] * t.w[2];
  for (int k = 0; k < 3; ++k) {
    const glm::vec2 d = t.uv[k] - a.uv;
    a.ddx += t.dx[k] * d;
    a.ddy += t.dy[k] * d;
  }
  a.ddx *= s, a.ddy *= s;
  return a;
}

// The lookup's footprint in `shape` at barycentrics b.
inline spectral::TextureFootprint texture_footprint_at(const TriangleTexcoords& t, const float b[3],
                                                       const spectral::TextureShape& shape) {
  const TexcoordsAt a = texcoords_at(t, b);
  const float lambda =
      t.has_derivatives ? spectral::texture_lod(shape, a.ddx.x, a.ddx.y, a.ddy.x, a.ddy.y) : -1.0f;
  return spectral::texture_footprint(shape, a.uv.x, a.uv.y, lambda);
}

}  // namespace spectrast::scene::shading
