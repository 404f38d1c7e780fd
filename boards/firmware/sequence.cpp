#include "boards/firmware/sequence.h"

namespace spectrast::firmware {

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

void sequence_frame(const runtime::AssetPack& pack, int32_t width, int32_t height, uint32_t frame,
                    uint32_t frames, SequenceFrame* out, Motion motion) {
  const runtime::PackHeader& h = pack.header();
  const double turn = frames == 0 ? 0.0 : double(frame) / double(frames);
  double s, c;
  sin_cos_turns(motion.orbit ? turn : 0.0, &s, &c);
  // The eye turns about the vertical through the target.
  const float d[3] = {h.eye[0] - h.target[0], h.eye[1] - h.target[1], h.eye[2] - h.target[2]};
  const float eye[3] = {h.target[0] + float(c * d[0] + s * d[2]), h.eye[1],
                        h.target[2] + float(-s * d[0] + c * d[2])};
  runtime::look_at(eye, h.target, h.up, out->input.camera.view);
  double sh, ch;
  sin_cos_turns(h.fov_y_deg / 720.0, &sh, &ch);  // half the field of view
  runtime::perspective(float(sh / ch), float(width) / float(height), h.z_near, h.z_far,
                       out->input.camera.projection);
  double so, co;
  sin_cos_turns(motion.spin ? 2.0 * turn : 0.0, &so, &co);
  const uint32_t n =
      pack.mesh_count() < kSequenceInstances ? pack.mesh_count() : kSequenceInstances;
  for (uint32_t i = 0; i < n; ++i) {
    runtime::Instance& inst = out->instances[i];
    const runtime::MeshRecord& m = *pack.mesh(i).record;
    inst.mesh = i;
    inst.material = m.material;
    inst.visible = true;
    const float cf = float(co), sf = float(so);
    const float rx[3][3] = {{1, 0, 0}, {0, cf, -sf}, {0, sf, cf}};
    const float ry[3][3] = {{cf, 0, sf}, {0, 1, 0}, {-sf, 0, cf}};
    const float(*r)[3] = i % 2 == 0 ? rx : ry;
    // p -> R (p - centre) + centre.
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) inst.model[row][col] = r[row][col];
      inst.model[row][3] = m.center[row] - ((r[row][0] * m.center[0] + r[row][1] * m.center[1]) +
                                            r[row][2] * m.center[2]);
    }
  }
  for (uint32_t l = 0; l < pack.light_count(); ++l) {
    const runtime::LightRecord& rec = pack.light(l);
    for (int k = 0; k < 3; ++k) out->lights[l].vector[k] = rec.vector[k];
    out->lights[l].dimmer = 1.0f;
  }
  out->input.instances = out->instances;
  out->input.instance_count = n;
  out->input.lights = out->lights;
  out->input.light_count = pack.light_count();
}

}  // namespace spectrast::firmware

namespace spectrast::firmware {

runtime::BandSink HashingSink::sink() {
  runtime::BandSink s;
  s.user = this;
  s.send = [](void* user, const runtime::Band& b) {
    auto* self = static_cast<HashingSink*>(user);
    const uint32_t row = uint32_t(b.stride);  // a strip buffer holds rows of exactly its width
    for (int32_t y = 0; y < b.height; ++y)
      self->hash = fnv1a(self->hash, b.pixels + y * b.stride, row);
  };
  return s;
}

runtime::FrameResult render_sequence_frame(runtime::Renderer& r, const runtime::AssetPack& pack,
                                           uint32_t index, uint8_t* framebuffer, uint64_t* hash) {
  const runtime::RuntimeConfig& c = r.config();
  SequenceFrame f;
  sequence_frame(pack, c.width, c.height, index, kSequenceFrames, &f);
  const int32_t row = c.width * runtime::bytes_per_pixel(c.format);
  if (c.output == runtime::OutputMode::kFrame) {
    const runtime::FrameResult result = r.render(f.input, framebuffer, row);
    // Rows without padding: the frame's bytes in one run.
    if (hash != nullptr) *hash = fnv1a(kFnvOffset, framebuffer, uint32_t(row * c.height));
    return result;
  }
  if (hash == nullptr) return r.render(f.input, runtime::BandSink{});
  HashingSink sink;
  const runtime::FrameResult result = r.render(f.input, sink.sink());
  *hash = sink.hash;
  return result;
}

}  // namespace spectrast::firmware
