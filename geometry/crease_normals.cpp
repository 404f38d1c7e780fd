#include "geometry/crease_normals.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace spectrast::geometry {

std::vector<glm::vec3> crease_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<uint32_t>& corner_position,
                                      float crease_cos) {
  const size_t faces = corner_position.size() / 3;
  // Each face's normal, twice its area long, and its unit direction for the crease test (in
  // double: the cross product of nearly parallel edges cancels in float).
  std::vector<glm::dvec3> area_normal(faces);
  std::vector<glm::vec3> unit(faces, glm::vec3(0));
  for (size_t f = 0; f < faces; ++f) {
    const glm::dvec3 a = positions[corner_position[3 * f]];
    const glm::dvec3 b = positions[corner_position[3 * f + 1]];
    const glm::dvec3 c = positions[corner_position[3 * f + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    area_normal[f] = n;
    const double length = glm::length(n);
    if (length > 0 && std::isfinite(length)) unit[f] = glm::vec3(n / length);
  }
  // The faces around each position, in face order (compressed rows: faces_at[first[p] ..
  // first[p + 1])), so every corner sums its neighbours in the same order and corners with the
  // same faces get the same bits.
  std::vector<uint32_t> first(positions.size() + 1, 0);
  for (uint32_t p : corner_position) ++first[p + 1];
  for (size_t p = 0; p < positions.size(); ++p) first[p + 1] += first[p];
  std::vector<uint32_t> faces_at(corner_position.size());
  std::vector<uint32_t> fill(first.begin(), first.end() - 1);
  for (size_t k = 0; k < corner_position.size(); ++k)
    faces_at[fill[corner_position[k]]++] = uint32_t(k / 3);

  std::vector<glm::vec3> normals(corner_position.size());
  for (size_t k = 0; k < corner_position.size(); ++k) {
    const size_t f = k / 3;
    const uint32_t p = corner_position[k];
    glm::dvec3 sum(0);
    for (uint32_t i = first[p]; i < first[p + 1]; ++i) {
      const uint32_t g = faces_at[i];
      // A face without area has no direction to crease against: it takes every face around.
      const bool smooth =
          g == f || unit[f] == glm::vec3(0) || glm::dot(unit[f], unit[g]) >= crease_cos;
      if (smooth) sum += area_normal[g];
    }
    const double length = glm::length(sum);
    normals[k] = length > 0 && std::isfinite(length) ? glm::vec3(sum / length)
                 : unit[f] != glm::vec3(0)           ? unit[f]
                                                     : glm::vec3(0, 0, 1);
  }
  return normals;
}

}  // namespace spectrast::geometry
