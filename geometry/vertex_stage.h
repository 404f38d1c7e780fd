// The host vertex stage: object positions through model, view and projection matrices (GLM,
// zero-to-one depth) into the rasterizer's clip space.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "geometry/mesh.h"
#include "raster/vertex.h"

namespace spectrast::geometry {

struct Camera {
  glm::vec3 eye{0, 0, 4};
  glm::vec3 target{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fov_y_deg = 40.0f;
  float near_plane = 0.1f;
  float far_plane = 100.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

void to_clip(const std::vector<glm::vec3>& positions, const glm::mat4& model_view_projection,
             std::vector<raster::ClipVertex>& out);

}  // namespace spectrast::geometry
