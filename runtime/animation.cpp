#include "runtime/animation.h"

namespace spectrast::runtime {

void sin_cos_turns(double turns, double* s, double* c) {
  const double pi = 3.14159265358979323846;
  double t = turns - double(int64_t(turns));  // (-1, 1)
  if (t > 0.5) t -= 1.0;
  if (t < -0.5) t += 1.0;
  const double x = 2.0 * pi * t, x2 = x * x;  // |x| <= pi: 24 terms reach 1e-17
  double sin_sum = 0, cos_sum = 0, term_s = x, term_c = 1;
  for (int k = 0; k < 24; ++k) {
    sin_sum += term_s;
    cos_sum += term_c;
    term_s *= -x2 / double((2 * k + 2) * (2 * k + 3));
    term_c *= -x2 / double((2 * k + 1) * (2 * k + 2));
  }
  *s = sin_sum;
  *c = cos_sum;
}

namespace {

// Rotation by the angle whose sine and cosine are s and c about unit axis a (Rodrigues):
// R = c I + s [a]x + (1 - c) a a^T.
void rotation(const float a[3], float s, float c, float r[3][3]) {
  const float t = 1.0f - c;
  r[0][0] = c + t * a[0] * a[0];
  r[0][1] = t * a[0] * a[1] - s * a[2];
  r[0][2] = t * a[0] * a[2] + s * a[1];
  r[1][0] = t * a[1] * a[0] + s * a[2];
  r[1][1] = c + t * a[1] * a[1];
  r[1][2] = t * a[1] * a[2] - s * a[0];
  r[2][0] = t * a[2] * a[0] - s * a[1];
  r[2][1] = t * a[2] * a[1] + s * a[0];
  r[2][2] = c + t * a[2] * a[2];
}

}  // namespace

void animation_frame(const AssetPack& pack, int32_t width, int32_t height, uint32_t frame,
                     AnimationFrame* out) {
  const PackHeader& h = pack.header();
  const uint32_t frames = h.animation_frames;
  const double phase = double(frame % frames) / double(frames);
  double s, c;
  sin_cos_turns(double(h.orbit_turns) * phase, &s, &c);
  // The eye turns about the vertical through the target.
  const float d[3] = {h.eye[0] - h.target[0], h.eye[1] - h.target[1], h.eye[2] - h.target[2]};
  const float eye[3] = {h.target[0] + float(c * d[0] + s * d[2]), h.eye[1],
                        h.target[2] + float(-s * d[0] + c * d[2])};
  look_at(eye, h.target, h.up, out->input.camera.view);
  double sh, ch;
  sin_cos_turns(double(h.fov_y_deg) / 720.0, &sh, &ch);  // half the field of view
  perspective(float(sh / ch), float(width) / float(height), h.z_near, h.z_far,
              out->input.camera.projection);
  const uint32_t n =
      pack.mesh_count() < kAnimatedInstances ? pack.mesh_count() : kAnimatedInstances;
  for (uint32_t i = 0; i < n; ++i) {
    Instance& inst = out->instances[i];
    const MeshRecord& m = *pack.mesh(i).record;
    inst.mesh = i;
    inst.material = m.material;
    inst.visible = true;
    double so, co;
    sin_cos_turns(double(m.spin_turns) * phase, &so, &co);
    float r[3][3];
    rotation(m.spin_axis, float(so), float(co), r);
    // p -> R (p - centre) + centre.
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) inst.model[row][col] = r[row][col];
      inst.model[row][3] = m.center[row] - ((r[row][0] * m.center[0] + r[row][1] * m.center[1]) +
                                            r[row][2] * m.center[2]);
    }
  }
  for (uint32_t l = 0; l < pack.light_count(); ++l) {
    const LightRecord& rec = pack.light(l);
    for (int k = 0; k < 3; ++k) out->lights[l].vector[k] = rec.vector[k];
    out->lights[l].dimmer = 1.0f;
  }
  out->input.instances = out->instances;
  out->input.instance_count = n;
  out->input.lights = out->lights;
  out->input.light_count = pack.light_count();
}

}  // namespace spectrast::runtime
