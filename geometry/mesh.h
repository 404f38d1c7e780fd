// Indexed triangle meshes generated on the host: the built-in shapes of demos, tests and benches.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace spectrast::geometry {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit, per vertex
  std::vector<uint32_t> indices;   // three per triangle, counter-clockwise seen from outside
  // Texture coordinates, one per vertex or none: glTF's convention, (0, 0) the image's top-left
  // texel and v growing downwards.
  std::vector<glm::vec2> uvs;

  uint32_t triangle_count() const { return static_cast<uint32_t>(indices.size() / 3); }
};

// Appends `from` to `to`, its indices offset; where only one of them has texture coordinates, the
// other's vertices take (0, 0).
void append(Mesh& to, const Mesh& from);

// A UV sphere: `rings` latitude bands, `segments` longitude steps; 2 * segments * (rings - 1)
// triangles. Every vertex lies on the sphere and every quad is planar, so the mesh is convex.
Mesh uv_sphere(float radius, uint32_t segments, uint32_t rings);

// The sphere whose triangle count is closest to (and at least) `triangles`, with rings =
// segments/2.
Mesh uv_sphere_with_triangles(float radius, uint32_t triangles);

// A torus around the y axis: major radius R, tube radius r; 2 * segments * sides triangles.
Mesh torus(float major_radius, float minor_radius, uint32_t segments, uint32_t sides);

}  // namespace spectrast::geometry
