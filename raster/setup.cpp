#include "raster/setup.h"

namespace spectrast::raster {

// Thousands of these fill a frame's arena: a field that grows it is a decision, not an accident.
static_assert(sizeof(TriangleSetup) <= 120, "TriangleSetup grew past 120 bytes");

namespace {

int32_t abs32(int32_t v) {
  return v < 0 ? -v : v;
}

}  // namespace

SetupResult setup_triangle(const SnappedVertex v[3], int64_t area2, const SetupState& state,
                           TriangleSetup* out) {
  const SetupResult verdict = orientation_result(area2, state);
  if (verdict != SetupResult::kOk) return verdict;
  const int32_t orientation = area2 > 0 ? 1 : -1;
  area2 *= orientation;

  // Bounding box of the samples the triangle can cover, clipped to the viewport.
  const SubpixelBox vb = vertex_box(v);
  auto [px0, py0, px1, py1] = pixel_box(vb, state.sample_reach);
  px0 = px0 < 0 ? 0 : px0;
  py0 = py0 < 0 ? 0 : py0;
  px1 = px1 > state.width ? state.width : px1;
  py1 = py1 > state.height ? state.height : py1;
  if (px0 >= px1 || py0 >= py1) return SetupResult::kOutside;

  int32_t widest = 0;
  for (int k = 0; k < 3; ++k) {
    const SnappedVertex& from = v[(k + 1) % 3];
    const SnappedVertex& to = v[(k + 2) % 3];
    // edge_coefficients (setup.h), written out: through the helper GCC 12 allocates this loop's
    // registers worse (docs/performance-log.md).
    // Direction of the edge as the positively oriented triangle runs it.
    const int32_t dx = (to.x - from.x) * orientation;
    const int32_t dy = (to.y - from.y) * orientation;
    const int32_t a = -dy;
    const int32_t b = dx;
    // y down: a left edge runs upwards (dy < 0); a top edge is horizontal and runs right: top
    // or left when the first nonzero of (a, b) is positive (|a|, |b| < 2^23: no overflow).
    const int32_t lead = a != 0 ? a : b;
    out->a[k] = a;
    out->b[k] = b;
    out->bias[k] = static_cast<int32_t>(static_cast<uint32_t>(lead - 1) >> 31);
    out->c[k] = -(int64_t{a} * from.x + int64_t{b} * from.y) - out->bias[k];
    const int32_t extent = abs32(a) + abs32(b);
    widest = extent > widest ? extent : widest;
  }
  out->area2 = area2;
  out->px0 = px0;
  out->py0 = py0;
  out->px1 = px1;
  out->py1 = py1;
  out->fits_int32 = int64_t{widest} * kBlockSpanSub < (int64_t{1} << 31);
  // An edge's value is 0 at its vertices, and a pixel centre of a block-aligned rectangle inside
  // the box is within the box's extent plus 3 pixels and the sample reach (< 1024 subpixels) of
  // them on each axis: |E| <= widest * (extent + 1024). With the bias that must stay below 2^31
  // (what lanes_fit_int32 would find for each rectangle, here once per triangle).
  const int32_t span_sub = vb.extent() + 1024;
  out->lanes_int32 = int64_t{widest} * span_sub < (int64_t{1} << 31) - 2;

  // As float, correctly rounded either way: from int32 where it fits (one FPU instruction on a
  // 32-bit core, where int64 is a library call).
  const float area2_f = area2 <= INT32_MAX ? static_cast<float>(static_cast<int32_t>(area2))
                                           : static_cast<float>(area2);
  const float inv_area2 = 1.0f / area2_f;
  out->z0 = v[0].z;
  out->dz_de1 = (v[1].z - v[0].z) * inv_area2;
  out->dz_de2 = (v[2].z - v[0].z) * inv_area2;
  for (int k = 0; k < 3; ++k) out->inv_w[k] = v[k].inv_w;
  out->clip_poly = -1;
  return SetupResult::kOk;
}

}  // namespace spectrast::raster
