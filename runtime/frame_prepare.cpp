// Renderer::prepare: the per-frame state of every visible instance (instance_state.h) and the
// pixels each of its meshlets can reach, before the frame's first pass.
#include "runtime/draw_order.h"
#include "runtime/instance_state.h"
#include "runtime/lobe_bound.h"

namespace spectrast::runtime {
namespace {

using Mat4 = float[4][4];

void multiply(const Mat4 a, const Mat4 b, Mat4 out) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      out[r][c] = ((a[r][0] * b[0][c] + a[r][1] * b[1][c]) + a[r][2] * b[2][c]) + a[r][3] * b[3][c];
}

float abs_f(float v) {
  return v < 0 ? -v : v;
}

// round(v * scale) as int64 when |v * scale| < limit, else false.
bool to_fixed(float v, float scale, float limit, int64_t* out) {
  const float s = v * scale;
  if (!(abs_f(s) < limit)) return false;  // also NaN
  *out = int64_t(s < 0 ? s - 0.5f : s + 0.5f);
  return true;
}

// a * q16 >> 16, saturating to int32 (Q8.24 coefficients times a Q16.16 dimmer).
int32_t dim(int32_t a, int64_t dimmer_q16) {
  const int64_t v = (int64_t{a} * dimmer_q16) >> 16;
  return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : int32_t(v));
}

// The pixels a meshlet can reach: its vertices lie in its box, whose projection is the convex
// hull of its eight corners' while all lie in front of the eye (w > 0). Padded by 2 pixels for
// the float rounding here against the rasterizer's double snapping. False when it reaches no
// pixel; the whole frame when a corner is not in front.
bool pixel_range(float lo, float hi, int32_t size, int16_t out[2]) {
  if (!(hi >= -2.0f) || !(lo <= float(size) + 2.0f)) return false;
  out[0] = int16_t(lo < 2.0f ? 0 : int32_t(lo) - 2);
  out[1] = int16_t(hi > float(size - 3) ? size - 1 : int32_t(hi) + 2);
  return true;
}
bool meshlet_box(const MeshletRecord& r, const Mat4 m, int32_t width, int32_t height,
                 int16_t box[4]) {
  float x_lo = 3.0e38f, x_hi = -3.0e38f, lo = 3.0e38f, hi = -3.0e38f;
  for (int k = 0; k < 8; ++k) {
    const float p[3] = {k & 1 ? r.box_max[0] : r.box_min[0], k & 2 ? r.box_max[1] : r.box_min[1],
                        k & 4 ? r.box_max[2] : r.box_min[2]};
    const float x = ((m[0][0] * p[0] + m[0][1] * p[1]) + m[0][2] * p[2]) + m[0][3];
    const float y = ((m[1][0] * p[0] + m[1][1] * p[1]) + m[1][2] * p[2]) + m[1][3];
    const float w = ((m[3][0] * p[0] + m[3][1] * p[1]) + m[3][2] * p[2]) + m[3][3];
    if (!(w > 1e-6f)) {
      box[0] = 0, box[1] = int16_t(width - 1), box[2] = 0, box[3] = int16_t(height - 1);
      return true;
    }
    const float window_x = 0.5f * float(width) * (1.0f + x / w);
    const float window_y = 0.5f * float(height) * (1.0f - y / w);
    x_lo = window_x < x_lo ? window_x : x_lo;
    x_hi = window_x > x_hi ? window_x : x_hi;
    lo = window_y < lo ? window_y : lo;
    hi = window_y > hi ? window_y : hi;
  }
  return pixel_range(x_lo, x_hi, width, box) && pixel_range(lo, hi, height, box + 2);
}

}  // namespace

FrameStatus Renderer::prepare(const FrameInput& in, FrameResult& result) {
  const AssetPack& pack = *pack_;
  if (in.light_count != pack.light_count() || in.lights == nullptr ||
      in.instance_count > config_.max_instances || (in.instance_count > 0 && !in.instances)) {
    return FrameStatus::kBadInput;
  }
  Mat4 view_projection;
  multiply(in.camera.projection, in.camera.view, view_projection);
  // The eye from the rigid view matrix: -R^T t.
  const Mat4& v = in.camera.view;
  float eye[3];
  for (int c = 0; c < 3; ++c)
    eye[c] = -((v[0][c] * v[0][3] + v[1][c] * v[1][3]) + v[2][c] * v[2][3]);
  bool all_directional = true;
  for (uint32_t l = 0; l < pack.light_count(); ++l)
    all_directional = all_directional && pack.light(l).type == 0;

  uint32_t meshlets = 0;
  instance_count_ = 0;
  draw_count_ = 0;
  DepthRange depths;
  for (uint32_t i = 0; i < in.instance_count; ++i) {
    const Instance& inst = in.instances[i];
    if (inst.mesh >= pack.mesh_count() || inst.material >= pack.material_count())
      return FrameStatus::kBadInput;
    InstanceState& s = instances_[instance_count_];
    meshlet_first_[instance_count_] = meshlets;
    s.mesh = pack.mesh(inst.mesh);
    if (!inst.visible) s.mesh.record = nullptr;  // kept in order: the prim numbers stay put
    ++instance_count_;
    if (!inst.visible) continue;
    if (meshlets + s.mesh.record->meshlet_count > config_.max_meshlets)
      return FrameStatus::kBadInput;
    // The model matrix in the mesh's grid space, where the vertex stage and shading work:
    // model x (2^(16 - e) I, origin) (asset_format.h's PackedVertex), the scale exact.
    const MeshRecord& mr = *s.mesh.record;
    const float grid = exp2_int(16 - mr.position_exponent);
    float a[3][4];
    for (int r = 0; r < 3; ++r) {
      const auto& m = inst.model[r];
      for (int c = 0; c < 3; ++c) a[r][c] = m[c] * grid;
      a[r][3] = ((m[0] * mr.origin[0] + m[1] * mr.origin[1]) + m[2] * mr.origin[2]) + m[3];
    }
    // A = s R: its columns orthogonal with one length s, and no mirror (culling keeps winding).
    float gram[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        gram[r][c] = (a[0][r] * a[0][c] + a[1][r] * a[1][c]) + a[2][r] * a[2][c];
    const float s2 = gram[0][0];
    const float det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                      a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                      a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (!(s2 > 1e-12f) || !(det > 0)) return FrameStatus::kBadInput;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (abs_f(gram[r][c] - (r == c ? s2 : 0.0f)) > 1e-4f * s2) return FrameStatus::kBadInput;
    const Mat4 model = {{a[0][0], a[0][1], a[0][2], a[0][3]},
                        {a[1][0], a[1][1], a[1][2], a[1][3]},
                        {a[2][0], a[2][1], a[2][2], a[2][3]},
                        {0, 0, 0, 1}};
    multiply(view_projection, model, s.clip_from_object);
    // The meshlets' cones and boxes are in object units.
    const auto& o = inst.model;
    const Mat4 object_model = {{o[0][0], o[0][1], o[0][2], o[0][3]},
                               {o[1][0], o[1][1], o[1][2], o[1][3]},
                               {o[2][0], o[2][1], o[2][2], o[2][3]},
                               {0, 0, 0, 1}};
    Mat4 clip_from_object_units;
    multiply(view_projection, object_model, clip_from_object_units);
    if (config_.vertex_stage == VertexStage::kFixed)
      s.fixed_window = fixed_window_transform(s.clip_from_object, config_.width, config_.height);
    else
      s.float_window = float_window_transform(s.clip_from_object, config_.width, config_.height);
    // World point p to object: A^T (p - t) / s^2.
    const auto to_object = [&](const float p[3], float out[3]) {
      const float d[3] = {p[0] - a[0][3], p[1] - a[1][3], p[2] - a[2][3]};
      for (int c = 0; c < 3; ++c)
        out[c] = ((a[0][c] * d[0] + a[1][c] * d[1]) + a[2][c] * d[2]) / s2;
    };
    const float q16 = 65536.0f, q30 = 1073741824.0f, range = float(kMaxPositionQ16);
    float e[3];
    to_object(eye, e);
    if (!to_fixed(e[0], q16, range, &s.eye.x) || !to_fixed(e[1], q16, range, &s.eye.y) ||
        !to_fixed(e[2], q16, range, &s.eye.z)) {
      return FrameStatus::kBadInput;
    }
    const MaterialRecord& m = pack.material(inst.material);
    s.material.model = spectral::Model(m.model);
    s.material.specular = spectral::BakedSpecular(m.specular);
    s.material.has_diffuse = m.has_diffuse != 0;
    s.material.shininess_q8 = m.shininess_q8;
    s.lights.count = pack.light_count();
    LobeView lobe{s.material.model, 0.0f, {e[0], e[1], e[2]}, pack.light_count(), {}};
    for (uint32_t l = 0; l < pack.light_count(); ++l) {
      const LightState& ls = in.lights[l];
      fx::Light& out = s.lights.light[l];
      out.type = spectral::LightType(pack.light(l).type);
      float dimmer = ls.dimmer;
      float p[3];
      fx::Vec3& target = out.type == spectral::LightType::kPoint ? out.position : out.to_light;
      out.to_light = out.position = {0, 0, 0};
      if (out.type == spectral::LightType::kPoint) {
        to_object(ls.vector, p);
        dimmer /= s2;  // 1 / r^2 in object units is s^2 times the world's
      } else {
        for (int c = 0; c < 3; ++c)
          p[c] = (a[0][c] * ls.vector[0] + a[1][c] * ls.vector[1]) + a[2][c] * ls.vector[2];
        const float n = __builtin_sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (!(n > 0)) return FrameStatus::kBadInput;
        for (float& c : p) c /= n;
      }
      const bool point = out.type == spectral::LightType::kPoint;
      lobe.light[l] = {point, {p[0], p[1], p[2]}};
      const float fixed_scale = point ? q16 : q30, limit = point ? range : 1.5f * q30;
      int64_t dimmer_q16;
      if (!to_fixed(p[0], fixed_scale, limit, &target.x) ||
          !to_fixed(p[1], fixed_scale, limit, &target.y) ||
          !to_fixed(p[2], fixed_scale, limit, &target.z) || !(dimmer >= 0) ||
          !to_fixed(dimmer, q16, 256.0f * q16, &dimmer_q16)) {
        return FrameStatus::kBadInput;
      }
      fx::BakedPair& pair = s.material.pair[l];
      const BakedPairRecord& baked = light_pair(inst.material, l);
      for (int c = 0; c < 3; ++c) {
        pair.kd[c] = dim(baked.kd[c], dimmer_q16);
        pair.ks[c] = dim(baked.ks[c], dimmer_q16);
      }
      if (s.material.specular == spectral::BakedSpecular::kTable) {
        for (int j = 0; j < spectral::kBakedTableSize; ++j)
          for (int c = 0; c < 3; ++c) pair.table[j][c] = dim(baked.table[j][c], dimmer_q16);
      }
    }
    s.kernel = select_kernel(m, all_directional);
    s.lobe_free_kernel = select_lobe_free_kernel(m, all_directional);
    s.power = m.power == kNoPower ? &pack.power(0) : &pack.power(m.power);
    // Meshlets whose lobe is 0 at every pixel take the kernel without it (lobe_bound.h), for a
    // material the microcontroller tier shades whole (a sharper one takes the fast tier's).
    const bool lobe_bounds = config_.lobe_free_meshlets && m.power != kNoPower &&
                             m.shininess_q8 <= fx::kMcuMaxShininessQ8;
    lobe.theta_lo = __builtin_acosf(float(s.power->lo) * 0x1p-30f);
    const float to_grid = 1.0f / grid;
    // The meshlets: skipped whole when their cone culls them (cluster_cull.h: exactly the frame
    // the rasterizer would draw), else the rows they can reach and their place in the order.
    const raster::ClusterView view = raster::cluster_view(clip_from_object_units, raster_.config());
    // The draw order's key (draw_order.h): the least clip z of the meshlet's bounding sphere,
    // its centre's less the radius times how far clip z moves per object unit.
    const float* zr = clip_from_object_units[2];
    const float z_per_unit = __builtin_sqrtf((zr[0] * zr[0] + zr[1] * zr[1]) + zr[2] * zr[2]);
    for (uint32_t k = 0; k < s.mesh.record->meshlet_count; ++k) {
      int16_t* box = meshlet_boxes_[meshlets + k];
      const MeshletRecord& ml = s.mesh.meshlets[k];
      if (raster::cluster_never_drawn(ml.bounds, view) ||
          !meshlet_box(ml, clip_from_object_units, config_.width, config_.height, box)) {
        ++result.meshlets_culled;
        continue;
      }
      const float* c = ml.bounds.center;
      const float nearest =
          (((zr[0] * c[0] + zr[1] * c[1]) + zr[2] * c[2]) + zr[3]) - ml.bounds.radius * z_per_unit;
      float centre[3];
      for (int a = 0; a < 3; ++a) centre[a] = (c[a] - mr.origin[a]) * to_grid;
      const bool lobe_free =
          lobe_bounds && lobe_is_dark(lobe, centre, ml.bounds.radius * to_grid, ml);
      result.meshlets_lobe_free += lobe_free ? 1 : 0;
      draw_entries_[draw_count_++] = {
          nearest, (instance_count_ - 1) << 24 | (lobe_free ? kLobeFree : 0u) | k};
      depths.add(nearest);
    }
    meshlets += s.mesh.record->meshlet_count;
  }
  sort_draw_order(draw_entries_, draw_count_, depths, draw_order_);
  return FrameStatus::kOk;
}

}  // namespace spectrast::runtime
