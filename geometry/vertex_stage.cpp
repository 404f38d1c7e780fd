#include "geometry/vertex_stage.h"

#include <glm/gtc/matrix_transform.hpp>

namespace spectrast::geometry {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

void to_clip(const std::vector<glm::vec3>& positions, const glm::mat4& mvp,
             std::vector<raster::ClipVertex>& out) {
  out.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec4 c = mvp * glm::vec4(positions[i], 1.0f);
    out[i] = {c.x, c.y, c.z, c.w};
  }
}

}  // namespace spectrast::geometry
