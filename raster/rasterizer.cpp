#include "raster/rasterizer.h"

#include "raster/cluster_cull.h"
#include "raster/limits.h"
#include "raster/outcode.h"
#include "raster/snap.h"

namespace spectrast::raster {
// The fan of a triangle that was not clipped: its own three vertices. In static storage, so
// a submit loop passes its address rather than building it on the stack per triangle.
constexpr uint8_t kWholeTriangle[3] = {0, 1, 2};

namespace {

// Outcode bits: 0..6 outside clip plane p, 7..10 outside a viewport side, 11 non-finite.
constexpr uint32_t kPlaneW = 0, kPlaneNear = 1, kPlaneFar = 2, kPlaneGuard0 = 3;
constexpr uint32_t kClipBits = (1u << kMaxClipPlanes) - 1;
constexpr uint32_t kViewportBits = 0xfu << kMaxClipPlanes;
constexpr uint32_t kNonFinite = 1u << 11;
// A vertex state not computed yet (submit_clip_clusters): no outcode has this value.
constexpr uint32_t kPending = ~0u;
// A triangle is wholly outside when all three vertices are outside one of these half-spaces.
constexpr uint32_t kRejectBits =
    (1u << kPlaneW) | (1u << kPlaneNear) | (1u << kPlaneFar) | kViewportBits;

void to_homogeneous(const ClipVertex& v, double out[4]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = v.w;
}
void to_homogeneous(const WindowVertex& v, double out[4]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = 1.0;
}
bool finite(const ClipVertex& v) {
  return is_finite(v.x) && is_finite(v.y) && is_finite(v.z) && is_finite(v.w);
}
int32_t max3(int32_t a, int32_t b, int32_t c) {
  const int32_t m = a > b ? a : b;
  return m > c ? m : c;
}
int32_t min3(int32_t a, int32_t b, int32_t c) {
  const int32_t m = a < b ? a : b;
  return m < c ? m : c;
}
bool finite(const WindowVertex& v) {
  return is_finite(v.x) && is_finite(v.y) && is_finite(v.z);
}

}  // namespace

// outcode() leaves out the coefficients this sets to zero: change both together.
void Rasterizer::build_planes(const Viewport& vp) {
  const double g = kGuardBandPx;
  const double w = config_.width, h = config_.height;
  planes_[kPlaneW] = {{0, 0, 0, 1}, -kMinW};
  planes_[kPlaneNear] = {{0, 0, 1, 0}, 0};
  planes_[kPlaneFar] = {{0, 0, -1, 1}, 0};
  // window_x >= -g  <=>  scale_x * x + (offset_x + g) * w >= 0, for w > 0; likewise the rest.
  planes_[kPlaneGuard0 + 0] = {{vp.scale_x, 0, 0, vp.offset_x + g}, 0};
  planes_[kPlaneGuard0 + 1] = {{-vp.scale_x, 0, 0, g - vp.offset_x}, 0};
  planes_[kPlaneGuard0 + 2] = {{0, vp.scale_y, 0, vp.offset_y + g}, 0};
  planes_[kPlaneGuard0 + 3] = {{0, -vp.scale_y, 0, g - vp.offset_y}, 0};
  planes_[kMaxClipPlanes + 0] = {{vp.scale_x, 0, 0, vp.offset_x}, 0};
  planes_[kMaxClipPlanes + 1] = {{-vp.scale_x, 0, 0, w - vp.offset_x}, 0};
  planes_[kMaxClipPlanes + 2] = {{0, vp.scale_y, 0, vp.offset_y}, 0};
  planes_[kMaxClipPlanes + 3] = {{0, -vp.scale_y, 0, h - vp.offset_y}, 0};
  // Clip space (submit_clip): scale_x = offset_x = w / 2, -scale_y = offset_y = h / 2.
  symmetric_viewport_ = vp.scale_x > 0 && vp.scale_x == vp.offset_x && vp.offset_y > 0 &&
                        -vp.scale_y == vp.offset_y && w == 2 * vp.offset_x && h == 2 * vp.offset_y;
}

uint32_t Rasterizer::plane_bits(const double p[4], uint32_t first, uint32_t end) const {
  uint32_t code = 0;
  for (uint32_t i = first; i < end; ++i) {
    const ClipPlane& plane = planes_[i];
    const double d = plane.coef[0] * p[0] + plane.coef[1] * p[1] + plane.coef[2] * p[2] +
                     plane.coef[3] * p[3] + plane.bias;
    if (d < 0) code |= 1u << i;
  }
  return code;
}

inline uint32_t Rasterizer::outcode(const double p[4]) const {
  // W, near, far and the viewport sides without the terms build_planes gives a zero coefficient
  // (they use z and w, or x or y and w): for a finite p such a term adds a signed zero, which
  // changes no nonzero sum and no sign test, so the codes are plane_bits' with a third of the
  // multiplies.
  const auto beyond = [&](uint32_t i, int a, int b) {
    const ClipPlane& q = planes_[i];
    return q.coef[a] * p[a] + q.coef[b] * p[b] + q.bias < 0 ? 1u << i : 0u;
  };
  if (symmetric_viewport_ && inside_symmetric_viewport(p)) return 0;  // outcode.h
  uint32_t code =
      (planes_[kPlaneW].coef[3] * p[3] + planes_[kPlaneW].bias < 0 ? 1u << kPlaneW : 0u) |
      (planes_[kPlaneNear].coef[2] * p[2] + planes_[kPlaneNear].bias < 0 ? 1u << kPlaneNear : 0u) |
      beyond(kPlaneFar, 2, 3) | beyond(kMaxClipPlanes + 0, 0, 3) |
      beyond(kMaxClipPlanes + 1, 0, 3) | beyond(kMaxClipPlanes + 2, 1, 3) |
      beyond(kMaxClipPlanes + 3, 1, 3);
  // A vertex with w > 0 inside the viewport is inside the guard band too, in floating point as
  // well: each guard plane is its viewport side's plane with a larger w coefficient (offset + g
  // against offset, g - offset against size - offset, and g >= size), and rounding is monotone,
  // so its value is no smaller. Its four tests are skipped: the codes are the same.
  static_assert(kGuardBandPx >= kMaxViewportPx, "guard planes lie outside the viewport planes");
  if ((code & ((1u << kPlaneW) | kViewportBits)) != 0)
    code |= plane_bits(p, kPlaneGuard0, kPlaneGuard0 + 4);
  return code;
}

inline SnappedVertex Rasterizer::snap(const double p[4], const Viewport& vp) const {
  const double inv_w = 1.0 / p[3];
  SnappedVertex v;
  v.x = snap_to_subpixel(vp.scale_x * (p[0] * inv_w) + vp.offset_x);
  v.y = snap_to_subpixel(vp.scale_y * (p[1] * inv_w) + vp.offset_y);
  double z = p[2] * inv_w;
  z = z < 0 ? 0 : (z > 1 ? 1 : z);  // clipping leaves only rounding error outside [0, 1]
  v.z = static_cast<float>(z);
  v.inv_w = static_cast<float>(inv_w);
  return v;
}

Rasterizer::Viewport Rasterizer::clip_viewport() const {
  const double half_w = config_.width * 0.5, half_h = config_.height * 0.5;
  return {half_w, half_w, -half_h, half_h};
}

void Rasterizer::submit_clip(const ClipVertex* vertices, uint32_t vertex_count,
                             const uint32_t* indices, uint32_t triangle_count, uint32_t prim_base) {
  submit(vertices, vertex_count, indices, triangle_count, prim_base, clip_viewport());
}
void Rasterizer::submit_clip(const ClipVertex* vertices, uint32_t vertex_count,
                             const uint8_t* indices, uint32_t triangle_count, uint32_t prim_base) {
  submit(vertices, vertex_count, indices, triangle_count, prim_base, clip_viewport());
}

void Rasterizer::submit_window(const WindowVertex* vertices, uint32_t vertex_count,
                               const uint32_t* indices, uint32_t triangle_count,
                               uint32_t prim_base) {
  submit(vertices, vertex_count, indices, triangle_count, prim_base, Viewport{1, 0, 1, 0});
}

bool Rasterizer::begin_submit(uint32_t vertex_count, uint32_t triangle_count,
                              const Viewport& viewport) {
  stats_.submitted += triangle_count;
  if (vertex_count > config_.max_vertices_per_submit) {
    stats_.dropped_capacity += triangle_count;
    return false;
  }
  build_planes(viewport);
  return true;
}

template <class Vertex>
inline void Rasterizer::vertex_state(const Vertex& vertex, VertexState& state,
                                     const Viewport& viewport) const {
  if (!finite(vertex)) {
    state.outcode = kNonFinite;
    return;
  }
  double p[4];
  to_homogeneous(vertex, p);
  state.outcode = outcode(p);
  if ((state.outcode & kClipBits) == 0) state.snapped = snap(p, viewport);
}

template <class Vertex, class Index>
void Rasterizer::submit(const Vertex* vertices, uint32_t vertex_count, const Index* indices,
                        uint32_t triangle_count, uint32_t prim_base, const Viewport& viewport) {
  if (!begin_submit(vertex_count, triangle_count, viewport)) return;
  for (uint32_t i = 0; i < vertex_count; ++i)
    vertex_state(vertices[i], vertex_states_[i], viewport);
  with_pass([&](auto pass) {
    submit_triangles<Vertex, false, Index, decltype(pass)::value>(
        vertices, vertex_count, indices, 0, triangle_count, prim_base, viewport);
  });
}

void Rasterizer::submit_clip_clusters(const ClipVertex* vertices, uint32_t vertex_count,
                                      const uint32_t* indices, uint32_t triangle_count,
                                      const ClusterBounds* clusters, uint32_t cluster_triangles,
                                      const ClusterView& view) {
  if (cluster_triangles == 0) {  // no clusters to skip
    submit_clip(vertices, vertex_count, indices, triangle_count, 0);
    return;
  }
  const Viewport viewport = clip_viewport();
  if (!begin_submit(vertex_count, triangle_count, viewport)) return;
  // Vertex states are computed when a drawn cluster's triangle first uses them.
  for (uint32_t i = 0; i < vertex_count; ++i) vertex_states_[i].outcode = kPending;
  for (uint32_t first = 0, c = 0; first < triangle_count; first += cluster_triangles, ++c) {
    const uint32_t left = triangle_count - first;
    const uint32_t n = left < cluster_triangles ? left : cluster_triangles;
    if (!cluster_never_drawn(clusters[c], view)) {
      with_pass([&](auto pass) {
        submit_triangles<ClipVertex, true, uint32_t, decltype(pass)::value>(
            vertices, vertex_count, indices, first, first + n, 0, viewport);
      });
    } else if (config_.immediate || setup_count_ < config_.max_triangles) {
      stats_.culled += n;  // as each would have been (cluster_cull.h)
    } else {
      stats_.dropped_capacity += n;  // the early cull test is skipped when setups are full
    }
  }
}

template <class Vertex, bool kLazy, class Index, Rasterizer::Pass kPass>
void Rasterizer::submit_triangles(const Vertex* vertices, uint32_t vertex_count,
                                  const Index* indices, uint32_t first, uint32_t end,
                                  uint32_t prim_base, const Viewport& viewport) {
  for (uint32_t t = first; t < end; ++t) {
    const Index* tri = indices + 3 * t;
    const uint32_t prim = prim_base + t;
    const uint32_t top = tri[0] > tri[1] ? tri[0] : tri[1];
    if ((top > tri[2] ? top : uint32_t{tri[2]}) >= vertex_count) {
      ++stats_.non_finite;
      continue;
    }
    const VertexState* s[3] = {&vertex_states_[tri[0]], &vertex_states_[tri[1]],
                               &vertex_states_[tri[2]]};
    if constexpr (kLazy) {
      // Unrolled: GCC 12 otherwise keeps the loop (its body, the vertex pass, is too large to
      // peel) and spills the three state pointers to walk them (docs/performance-log.md).
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) {
        if (s[k]->outcode == kPending)
          vertex_state(vertices[tri[k]], vertex_states_[tri[k]], viewport);
      }
    }
    const uint32_t any = s[0]->outcode | s[1]->outcode | s[2]->outcode;
    const uint32_t all = s[0]->outcode & s[1]->outcode & s[2]->outcode;
    if ((any & kNonFinite) != 0) {
      ++stats_.non_finite;
    } else if ((all & kRejectBits) != 0) {
      ++stats_.outside;
    } else if ((any & kClipBits) == 0) {
      if (kPass != Pass::kFrame && outside_window(s[0]->snapped, s[1]->snapped, s[2]->snapped)) {
        ++stats_.outside;  // before its area: a strip's window leaves out most of a meshlet
        continue;
      }
      // Culled and degenerate triangles (half of a closed mesh) are counted here, before their
      // copy and setup, which would decide the same; with the setups full, add() counts them
      // dropped as before.
      const int64_t area2 = signed_area2(s[0]->snapped, s[1]->snapped, s[2]->snapped);
      const SetupResult early = orientation_result(area2, setup_state_);
      if (early != SetupResult::kOk &&
          (kPass == Pass::kImmediate || setup_count_ < config_.max_triangles)) {
        count(early);
        continue;
      }
      const SnappedVertex v[3] = {s[0]->snapped, s[1]->snapped, s[2]->snapped};
      count(kPass == Pass::kImmediate ? to_sink(v, area2, prim, nullptr, kWholeTriangle)
                                      : add<kPass>(v, area2, prim, -1, kWholeTriangle));
    } else {
      double p[3][4];
      for (int k = 0; k < 3; ++k) to_homogeneous(vertices[tri[k]], p[k]);
      ++stats_.clipped;
      clip_and_add(p, any & kClipBits, prim, viewport);
    }
  }
}

void Rasterizer::submit_snapped(const SnappedVertex* vertices, uint32_t vertex_count,
                                const uint32_t* indices, uint32_t triangle_count,
                                uint32_t prim_base) {
  with_pass([&](auto pass) {
    submit_snapped_triangles<uint32_t, decltype(pass)::value>(vertices, vertex_count, indices,
                                                              triangle_count, prim_base);
  });
}
void Rasterizer::submit_snapped(const SnappedVertex* vertices, uint32_t vertex_count,
                                const uint8_t* indices, uint32_t triangle_count, uint32_t prim_base,
                                Reach reach) {
  if (config_.immediate && reach == Reach::kInsideWindow) {
    submit_snapped_triangles<uint8_t, Pass::kImmediate, true>(vertices, vertex_count, indices,
                                                              triangle_count, prim_base);
    return;
  }
  with_pass([&](auto pass) {
    submit_snapped_triangles<uint8_t, decltype(pass)::value>(vertices, vertex_count, indices,
                                                             triangle_count, prim_base);
  });
}

template <class Index, Rasterizer::Pass kPass, bool kInsideWindow>
void Rasterizer::submit_snapped_triangles(const SnappedVertex* vertices, uint32_t vertex_count,
                                          const Index* indices, uint32_t triangle_count,
                                          uint32_t prim_base) {
  stats_.submitted += triangle_count;
  for (uint32_t t = 0; t < triangle_count; ++t) {
    submit_snapped_triangle<Index, kPass, kInsideWindow, false>(vertices, vertex_count,
                                                                indices + 3 * t, prim_base + t);
  }
}

template <class Index, Rasterizer::Pass kPass, bool kInsideWindow, bool kCarry>
inline bool Rasterizer::submit_snapped_triangle(const SnappedVertex* vertices,
                                                uint32_t vertex_count, const Index* tri,
                                                uint32_t prim) {
  const uint32_t top = tri[0] > tri[1] ? tri[0] : tri[1];
  if ((top > tri[2] ? top : uint32_t{tri[2]}) >= vertex_count) {
    ++stats_.non_finite;
    return false;
  }
  const SnappedVertex v[3] = {vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]};
  // Before the window's own tests: a triangle wholly below the window is carried too.
  const bool below = kCarry && max3(v[0].y, v[1].y, v[2].y) >= carry_y_lo_;
  if (kPass != Pass::kFrame && !kInsideWindow &&
      outside_window(v[0], v[1], v[2])) {  // as submit_triangles
    ++stats_.outside;
    return below;
  }
  const int64_t area2 = signed_area2(v[0], v[1], v[2]);
  const SetupResult early = orientation_result(area2, setup_state_);  // as submit_triangles
  if (early != SetupResult::kOk &&
      (kPass == Pass::kImmediate || setup_count_ < config_.max_triangles)) {
    count(early);
    return false;  // culled or degenerate here is so in every strip
  }
  count(kPass == Pass::kImmediate ? to_sink(v, area2, prim, nullptr, kWholeTriangle)
                                  : add<kPass>(v, area2, prim, -1, kWholeTriangle));
  return below;
}

void Rasterizer::submit_snapped_strip(const SnappedVertex* vertices, uint32_t vertex_count,
                                      const uint8_t* indices, uint32_t triangle_count,
                                      uint32_t prim_base, const TriangleMask* take,
                                      TriangleMask* carry) {
  if (!config_.immediate || triangle_count > kMaskTriangles) {
    stats_.submitted += triangle_count;  // counted as dropped: the frame is flagged
    stats_.dropped_capacity += triangle_count;
    return;
  }
  TriangleMask below{};  // written to carry at the end, so carry may be take
  const auto one = [&](uint32_t t) {
    if (submit_snapped_triangle<uint8_t, Pass::kImmediate, false, true>(
            vertices, vertex_count, indices + 3 * t, prim_base + t))
      below.bits[t / 32] |= 1u << (t % 32);
  };
  if (take == nullptr) {
    stats_.submitted += triangle_count;
    for (uint32_t t = 0; t < triangle_count; ++t) one(t);
  } else {
    for (uint32_t w = 0; w < kMaskTriangles / 32; ++w) {
      for (uint32_t bits = take->bits[w]; bits != 0; bits &= bits - 1) {
        const uint32_t t = w * 32 + uint32_t(__builtin_ctz(bits));
        if (t >= triangle_count) break;
        ++stats_.submitted;
        one(t);
      }
    }
  }
  if (carry != nullptr) *carry = below;
}

// True when no sample of the window can be inside the triangle, from its vertices' extent: what
// setup_triangle and add() would decide (their box of samples misses the window), before the
// area, the copy and the setup (begin_frame sets the reach).
inline bool Rasterizer::outside_window(const SnappedVertex& a, const SnappedVertex& b,
                                       const SnappedVertex& c) const {
  return max3(a.y, b.y, c.y) < reach_y_lo_ || min3(a.y, b.y, c.y) > reach_y_hi_ ||
         max3(a.x, b.x, c.x) < reach_x_lo_ || min3(a.x, b.x, c.x) > reach_x_hi_;
}

// A triangle to the sink (immediate), counted as a setup when drawn: an unclipped one (poly null)
// without add()'s test of the window's left and top end, which outside_window has made already
// (more tightly).
inline SetupResult Rasterizer::to_sink(const SnappedVertex v[3], int64_t area2, uint32_t prim,
                                       const ClipPolygon* poly, const uint8_t fan[3]) {
  const SetupResult drawn = sink_.draw(sink_.user, v, area2, prim, poly, fan);
  if (drawn == SetupResult::kOk) ++stats_.setups;
  return drawn;
}

// True when every sample the triangle could cover lies above or left of a window that does not
// start at the frame's corner (its samples lie within sample_reach of pixel centres, which lie
// half a pixel inside): it is not set up at all.
inline bool Rasterizer::above_or_left(const SnappedVertex v[3]) const {
  const int32_t reach = setup_state_.sample_reach + kSubpixelHalf;
  return offset_window_ && (max3(v[0].y, v[1].y, v[2].y) < origin_y() * kSubpixelOne - reach ||
                            max3(v[0].x, v[1].x, v[2].x) < origin_x() * kSubpixelOne - reach);
}

// A piece of a clipped triangle to the sink (immediate), as add() would take it.
SetupResult Rasterizer::draw_piece(const SnappedVertex v[3], int64_t area2, uint32_t prim,
                                   int32_t clip_poly, const uint8_t fan[3]) {
  return above_or_left(v) ? SetupResult::kOutside
                          : to_sink(v, area2, prim, &polygons_[clip_poly], fan);
}

void Rasterizer::count(SetupResult result) {
  switch (result) {
    case SetupResult::kOk:
      ++stats_.drawn;
      break;
    case SetupResult::kDropped:
      ++stats_.dropped_capacity;
      break;
    case SetupResult::kDegenerate:
      ++stats_.degenerate;
      break;
    case SetupResult::kCulled:
      ++stats_.culled;
      break;
    case SetupResult::kOutside:
      ++stats_.outside;
      break;
  }
}

void Rasterizer::clip_and_add(const double pos[3][4], uint32_t plane_mask, uint32_t prim,
                              const Viewport& viewport) {
  ClipPoint in[3];
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 4; ++i) in[k].pos[i] = pos[k][i];
    for (int i = 0; i < 3; ++i) in[k].bary[i] = i == k ? 1.0 : 0.0;
  }
  ClipPoint out[kMaxClipPoints];
  const int n = clip_triangle(in, planes_, plane_mask, out);
  if (n == 0) {
    ++stats_.outside;
    return;
  }
  if (polygon_count_ == config_.max_clipped) {
    count(SetupResult::kDropped);
    return;
  }
  const int32_t poly_index = static_cast<int32_t>(polygon_count_++);
  ClipPolygon& poly = polygons_[poly_index];
  SnappedVertex snapped[kMaxClipPoints];
  for (int i = 0; i < n; ++i) {
    snapped[i] = snap(out[i].pos, viewport);
    for (int k = 0; k < 3; ++k) poly.bary[i][k] = static_cast<float>(out[i].bary[k]);
  }
  // The polygon is convex, so its fan triangles share one orientation. The triangle counts once:
  // dropped if any piece was, else drawn if any piece was, else why the first piece was not.
  SetupResult outcome = SetupResult::kDegenerate;
  for (int i = 1; i + 1 < n; ++i) {
    const uint8_t fan[3] = {0, static_cast<uint8_t>(i), static_cast<uint8_t>(i + 1)};
    const SnappedVertex v[3] = {snapped[0], snapped[i], snapped[i + 1]};
    const int64_t area2 = signed_area2(v[0], v[1], v[2]);
    const SetupResult result = config_.immediate
                                   ? draw_piece(v, area2, prim, poly_index, fan)
                                   : add<Pass::kWindow>(v, area2, prim, poly_index, fan);
    if (result == SetupResult::kDropped ||
        (result == SetupResult::kOk && outcome != SetupResult::kDropped) ||
        outcome == SetupResult::kDegenerate) {
      outcome = result;
    }
  }
  count(outcome);
  if (config_.immediate) --polygon_count_;  // drawn: its room is the next one's
}

template <Rasterizer::Pass kPass>
SetupResult Rasterizer::add(const SnappedVertex v[3], int64_t area2, uint32_t prim,
                            int32_t clip_poly, const uint8_t fan[3]) {
  if (setup_count_ == config_.max_triangles) return SetupResult::kDropped;
  // A tile window's left and top end are applied here rather than in setup, which whole frames
  // (kFrame) skip. Its snapped coordinates stay the frame's, so edge values, and every covered
  // sample and its barycentrics, are the same whichever window sets a triangle up.
  if (kPass != Pass::kFrame && above_or_left(v)) return SetupResult::kOutside;
  TriangleSetup& t = setups_[setup_count_];
  const SetupResult result = setup_triangle(v, area2, setup_state_, &t);
  if (result != SetupResult::kOk) return result;
  if (kPass != Pass::kFrame && offset_window_) {
    const int32_t x0 = origin_x(), y0 = origin_y();
    t.px0 = t.px0 < x0 ? x0 : t.px0;
    t.py0 = t.py0 < y0 ? y0 : t.py0;
    if (t.px0 >= t.px1 || t.py0 >= t.py1) return SetupResult::kOutside;
  }
  t.prim = prim;
  t.clip_poly = clip_poly;
  for (int k = 0; k < 3; ++k) t.fan[k] = fan[k];
  if (!bin(setup_count_)) return SetupResult::kDropped;
  ++setup_count_;
  ++stats_.setups;
  if (!t.fits_int32) ++stats_.wide_setups;
  return SetupResult::kOk;
}

bool Rasterizer::bin(uint32_t setup_index) {
  const TriangleSetup& t = setups_[setup_index];
  // The box is inside the viewport (setup clamps it to the tile window), so unsigned division:
  // one shift each. Bins are the frame's tiles' (bin_index), whatever the window.
  const uint32_t tx0 = static_cast<uint32_t>(t.px0) / kTilePx;
  const uint32_t ty0 = static_cast<uint32_t>(t.py0) / kTilePx;
  const uint32_t tx1 = static_cast<uint32_t>(t.px1 - 1) / kTilePx;
  const uint32_t ty1 = static_cast<uint32_t>(t.py1 - 1) / kTilePx;
  if (tx0 == tx1 && ty0 == ty1) {  // most triangles of a fine mesh: one tile, no edge tests
    const uint32_t tile = ty0 * frame_tiles_x_ + tx0;
    if (bins_.chunks_needed(tile) > bins_.chunks_free()) return false;
    append(tile, setup_index);
    return true;
  }
  // Take the triangle whole or not at all: count the chunks it could need first.
  uint32_t needed = 0;
  for (uint32_t ty = ty0; ty <= ty1; ++ty) {
    for (uint32_t tx = tx0; tx <= tx1; ++tx)
      needed += bins_.chunks_needed(ty * frame_tiles_x_ + tx);
  }
  if (needed > bins_.chunks_free()) return false;
  for (uint32_t ty = ty0; ty <= ty1; ++ty) {
    for (uint32_t tx = tx0; tx <= tx1; ++tx) {
      const int32_t x0 = static_cast<int32_t>(tx) * kTilePx,
                    y0 = static_cast<int32_t>(ty) * kTilePx;
      const int32_t x1 = x0 + kTilePx, y1 = y0 + kTilePx;
      const SampleRect r =
          sample_rect(x0 > t.px0 ? x0 : t.px0, y0 > t.py0 ? y0 : t.py0, x1 < t.px1 ? x1 : t.px1,
                      y1 < t.py1 ? y1 : t.py1, setup_state_.sample_reach);
      if (edge_max(t, 0, r) < 0 || edge_max(t, 1, r) < 0 || edge_max(t, 2, r) < 0) continue;
      append(ty * frame_tiles_x_ + tx, setup_index);
    }
  }
  return true;
}

void Rasterizer::append(uint32_t tile, uint32_t setup_index) {
  bins_.append(tile, setup_index);
  ++stats_.bin_entries;
  stats_.bin_chunks_used = bins_.chunks_used();
}

}  // namespace spectrast::raster
