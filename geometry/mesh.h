// Indexed triangle meshes generated on the host: the built-in shapes of demos, tests and benches.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace spectrast::geometry {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit, per vertex
  std::vector<uint32_t> indices;   // three per triangle, counter-clockwise seen from outside

  uint32_t triangle_count() const { return static_cast<uint32_t>(indices.size() / 3); }
};

// A UV sphere: `rings` latitude bands, `segments` longitude steps; 2 * segments * (rings - 1)
// triangles. Every vertex lies on the sphere and every quad is planar, so the mesh is convex.
Mesh uv_sphere(float radius, uint32_t segments, uint32_t rings);

// The sphere whose triangle count is closest to (and at least) `triangles`, with rings =
// segments/2.
Mesh uv_sphere_with_triangles(float radius, uint32_t triangles);

// A torus around the y axis: major radius R, tube radius r; 2 * segments * sides triangles.
Mesh torus(float major_radius, float minor_radius, uint32_t segments, uint32_t sides);

}  // namespace spectrast::geometry
