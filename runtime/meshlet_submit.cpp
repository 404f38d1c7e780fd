// A strip's meshlets into the rasterizer (Renderer::submit_meshlet): each one's vertices snapped
// by the frame's vertex stage, or carried from the strip above (strip_carry.h), or through the
// clipping path when a vertex needs it.
#include "runtime/instance_state.h"
#include "runtime/renderer.h"
#include "runtime/strip_draw.h"

namespace spectrast::runtime {

// The meshlet's vertices snapped into out by the fixed-point stage (fixed_vertex.h); false when
// one of them needs the rasterizer's clipping path.
bool Renderer::snap_fixed(const InstanceState& s, const MeshletRecord& ml,
                          raster::SnappedVertex* out) {
  const uint32_t* to_mesh = s.mesh.meshlet_vertices + ml.first_vertex;
  const FixedWindowTransform f = s.fixed_window;  // a copy the stores cannot alias
  for (uint32_t v = 0; v < ml.vertex_count; ++v) {
    const int16_t* q = s.mesh.vertices[to_mesh[v]].position;
    const int32_t p[3] = {q[0], q[1], q[2]};  // Q16.16 in the grid space (asset_format.h)
    if (!fixed_snap(f, p, &out[v])) return false;
  }
  return true;
}

// The same by the single-precision stage (float_vertex.h).
bool Renderer::snap_float(const InstanceState& s, const MeshletRecord& ml,
                          raster::SnappedVertex* out) {
  const uint32_t* to_mesh = s.mesh.meshlet_vertices + ml.first_vertex;
  const FloatWindowTransform f = s.float_window;  // a copy the stores cannot alias
  for (uint32_t v = 0; v < ml.vertex_count; ++v) {
    if (!float_snap(f, s.mesh.vertices[to_mesh[v]].position, &out[v])) return false;
  }
  return true;
}

// The meshlet through the rasterizer's clipping path, from its clip-space vertices.
void Renderer::submit_clipped(const InstanceState& s, const MeshletRecord& ml, uint32_t prim) {
  // A copy the stores to clip_ cannot alias (both are float), so it stays in registers.
  float m[4][4];
  __builtin_memcpy(m, s.clip_from_object, sizeof m);
  const uint32_t* to_mesh = s.mesh.meshlet_vertices + ml.first_vertex;
  for (uint32_t v = 0; v < ml.vertex_count; ++v) {
    const int16_t* q = s.mesh.vertices[to_mesh[v]].position;
    // The grid position read as Q16.16 (asset_format.h), to float: exact.
    const float p[3] = {float(q[0]) * 0x1p-16f, float(q[1]) * 0x1p-16f, float(q[2]) * 0x1p-16f};
    float out[4];
    for (int r = 0; r < 4; ++r)
      out[r] = ((m[r][0] * p[0] + m[r][1] * p[1]) + m[r][2] * p[2]) + m[r][3];
    clip_[v] = {out[0], out[1], out[2], out[3]};
  }
  raster_.submit_clip(clip_, ml.vertex_count, s.mesh.meshlet_triangles + ml.first_triangle_byte,
                      ml.triangle_count, prim);
}

// The visited meshlet, transformed and submitted: its triangles drawn into the canvas. One that
// reaches across into the next strip keeps its snapped vertices and the mask of its triangles
// there in a carry slot while one is free (strip_carry.h).
void Renderer::submit_meshlet(StripCanvas& canvas, const Visit& m) {
  const InstanceState& s = instances_[m.i];
  const MeshletRecord& ml = s.mesh.meshlets[m.k];
  const uint8_t* tri = s.mesh.meshlet_triangles + ml.first_triangle_byte;  // read in place
  const uint32_t prim = prim_base(m.i, m.k);
  canvas.instance = &s;
  canvas.kernel = m.lobe_free ? s.lobe_free_kernel : s.kernel;  // null: black, no kernel
  raster_.set_sink(canvas.kernel == nullptr ? canvas.black : canvas.shaded);
  canvas.triangles = tri;
  canvas.to_mesh = s.mesh.meshlet_vertices + ml.first_vertex;
  if (CarriedMeshlet* c = carry_.carried(m.d)) {  // snapped by a strip above
    raster_.submit_snapped_strip(c->vertices, ml.vertex_count, tri, ml.triangle_count, prim,
                                 &c->reach_below, m.continues ? &c->reach_below : nullptr);
    if (!m.continues) carry_.release(m.d);
    return;
  }
  CarriedMeshlet* c = m.continues ? carry_.take(m.d) : nullptr;
  raster::SnappedVertex* snapped = c != nullptr ? c->vertices : snapped_;
  if (!(config_.vertex_stage == VertexStage::kFixed ? snap_fixed(s, ml, snapped)
                                                    : snap_float(s, ml, snapped))) {
    if (c != nullptr) carry_.release(m.d);
    return submit_clipped(s, ml, prim);
  }
  if (c != nullptr) {
    raster_.submit_snapped_strip(c->vertices, ml.vertex_count, tri, ml.triangle_count, prim,
                                 nullptr, &c->reach_below);
  } else {
    raster_.submit_snapped(snapped_, ml.vertex_count, tri, ml.triangle_count, prim, m.reach);
  }
}

}  // namespace spectrast::runtime
