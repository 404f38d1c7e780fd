// What a frame is drawn with, chosen at run time: the camera, each instance of a packed mesh
// (its placement, visibility and material), each packed light's direction or position and its
// dimmer. Matrices are float, row-major: a point p maps to M (p, 1).
#pragma once

#include <cstdint>

namespace spectrast::runtime {

struct Camera {
  // View (world -> eye, rigid: a rotation and a translation) and projection (eye -> clip, with
  // the 0 <= z <= w depth range; perspective() builds one).
  float view[4][4];
  float projection[4][4];
};

struct Instance {
  uint32_t mesh = 0;      // packed mesh
  uint32_t material = 0;  // packed material
  bool visible = true;
  // Object -> world: a rotation times a uniform scale, then a translation (shading is done in
  // object space, which needs angles and distance ratios kept: other matrices are refused).
  float model[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
};

struct LightState {
  float vector[3];     // directional: towards the light; point: its position (world units)
  float dimmer = 1.0;  // scales the packed intensity, 0 .. 255
};

struct FrameInput {
  Camera camera;
  const Instance* instances = nullptr;
  uint32_t instance_count = 0;
  const LightState* lights = nullptr;  // one per packed light
  uint32_t light_count = 0;
};

// Camera helpers from + - * / and sqrt only (correctly rounded IEEE operations), so a camera is
// the same bits on every target; the tangent of the half angle is the caller's (no libm).
void look_at(const float eye[3], const float target[3], const float up[3], float view[4][4]);
void perspective(float tan_half_fov_y, float aspect, float z_near, float z_far,
                 float projection[4][4]);

}  // namespace spectrast::runtime
