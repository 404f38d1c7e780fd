#include "runtime/frame_input.h"

namespace spectrast::runtime {
namespace {

void normalize(float v[3]) {
  const float n = __builtin_sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0) v[0] /= n, v[1] /= n, v[2] /= n;
}
void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

// Right-handed, the eye looking down -z (as glm::lookAt).
void look_at(const float eye[3], const float target[3], const float up[3], float view[4][4]) {
  float f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  normalize(f);
  float s[3];
  cross(f, up, s);
  normalize(s);
  float u[3];
  cross(s, f, u);
  const float* rows[3] = {s, u, f};
  for (int r = 0; r < 3; ++r) {
    const float sign = r == 2 ? -1.0f : 1.0f;
    for (int c = 0; c < 3; ++c) view[r][c] = sign * rows[r][c];
    view[r][3] = -(view[r][0] * eye[0] + view[r][1] * eye[1] + view[r][2] * eye[2]);
  }
  view[3][0] = view[3][1] = view[3][2] = 0;
  view[3][3] = 1;
}

// Depth 0 at the near plane, 1 at the far one (glm::perspectiveRH_ZO).
void perspective(float tan_half_fov_y, float aspect, float z_near, float z_far,
                 float projection[4][4]) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) projection[r][c] = 0;
  projection[0][0] = 1.0f / (aspect * tan_half_fov_y);
  projection[1][1] = 1.0f / tan_half_fov_y;
  projection[2][2] = z_far / (z_near - z_far);
  projection[2][3] = -(z_far * z_near) / (z_far - z_near);
  projection[3][2] = -1;
}

}  // namespace spectrast::runtime
