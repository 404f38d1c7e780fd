// Normals for the corners of a mesh whose file gives none, by the crease-angle rule that modelling
// tools apply to an "auto smooth" mesh (Blender's auto smooth, 3ds Max's smoothing threshold):
//
//   a corner of face f at position p takes the normalised sum of the face normals n_g, each
//   |n_g| = twice g's area (so the sum is area-weighted), of every face g that has a corner at p
//   and whose normal turns from f's by at most the crease angle (f itself included).
//
// So a curved surface comes out smooth and an edge sharper than the crease stays sharp: a cube's
// corners keep their three face normals, a sphere's corners get the mean of the six faces around
// them. Positions are the same when their index is (a file's duplicated coordinates stay apart).
// A face without area takes every face around each of its corners; a corner with no area around
// it at all gets +z.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace spectrast::geometry {

// The crease angle the OBJ reader uses: 30 degrees (as its cosine), Blender's default auto-smooth
// angle. A surface with twelve or more faces around a circle comes out curved; an octagonal
// prism (45 degrees between its sides) or a cube keeps its edges.
inline constexpr float kDefaultCreaseCos = 0.866025404f;

// positions: every position of the mesh; corner_position: three position indices a triangle, all
// below positions.size(). Returns one unit normal a corner, in corner order.
std::vector<glm::vec3> crease_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<uint32_t>& corner_position,
                                      float crease_cos = kDefaultCreaseCos);

}  // namespace spectrast::geometry
