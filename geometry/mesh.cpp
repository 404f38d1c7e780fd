#include "geometry/mesh.h"

#include <cmath>
#include <numbers>

namespace spectrast::geometry {

void append(Mesh& to, const Mesh& from) {
  const auto base = uint32_t(to.positions.size());
  if (!from.uvs.empty() || !to.uvs.empty()) {
    to.uvs.resize(base);
    if (from.uvs.empty()) {
      to.uvs.resize(base + from.positions.size(), glm::vec2(0));
    } else {
      to.uvs.insert(to.uvs.end(), from.uvs.begin(), from.uvs.end());
    }
  }
  to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
  to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
  for (const uint32_t i : from.indices) to.indices.push_back(base + i);
}

Mesh uv_sphere(float radius, uint32_t segments, uint32_t rings) {
  Mesh m;
  const double pi = std::numbers::pi;
  // Poles are single vertices; ring r (1 .. rings-1) has `segments` vertices.
  m.positions.push_back({0, radius, 0});
  m.normals.push_back({0, 1, 0});
  for (uint32_t r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (uint32_t s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      const glm::vec3 n(static_cast<float>(std::sin(theta) * std::cos(phi)),
                        static_cast<float>(std::cos(theta)),
                        static_cast<float>(-std::sin(theta) * std::sin(phi)));
      m.normals.push_back(n);
      m.positions.push_back(n * radius);
    }
  }
  const uint32_t south = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({0, -radius, 0});
  m.normals.push_back({0, -1, 0});
  auto ring = [&](uint32_t r, uint32_t s) { return 1 + (r - 1) * segments + s % segments; };
  for (uint32_t s = 0; s < segments; ++s) {
    m.indices.insert(m.indices.end(), {0, ring(1, s), ring(1, s + 1)});
  }
  for (uint32_t r = 1; r + 1 < rings; ++r) {
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = ring(r, s), b = ring(r, s + 1), c = ring(r + 1, s), d = ring(r + 1, s + 1);
      m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
    }
  }
  for (uint32_t s = 0; s < segments; ++s) {
    m.indices.insert(m.indices.end(), {south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  }
  return m;
}

Mesh uv_sphere_with_triangles(float radius, uint32_t triangles) {
  // 2 * segments * (segments / 2 - 1) >= triangles
  uint32_t segments = 4;
  while (2 * segments * (segments / 2 - 1) < triangles) segments += 2;
  return uv_sphere(radius, segments, segments / 2);
}

Mesh torus(float major_radius, float minor_radius, uint32_t segments, uint32_t sides) {
  Mesh m;
  const double pi = std::numbers::pi;
  for (uint32_t i = 0; i < segments; ++i) {
    const double u = 2 * pi * i / segments;
    for (uint32_t j = 0; j < sides; ++j) {
      const double v = 2 * pi * j / sides;
      const glm::vec3 n(static_cast<float>(std::cos(v) * std::cos(u)),
                        static_cast<float>(std::sin(v)),
                        static_cast<float>(-std::cos(v) * std::sin(u)));
      const glm::vec3 centre(static_cast<float>(major_radius * std::cos(u)), 0,
                             static_cast<float>(-major_radius * std::sin(u)));
      m.positions.push_back(centre + n * minor_radius);
      m.normals.push_back(n);
    }
  }
  auto at = [&](uint32_t i, uint32_t j) { return (i % segments) * sides + j % sides; };
  for (uint32_t i = 0; i < segments; ++i) {
    for (uint32_t j = 0; j < sides; ++j) {
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

}  // namespace spectrast::geometry
