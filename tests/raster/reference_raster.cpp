#include "tests/raster/reference_raster.h"

#include <algorithm>
#include <cfenv>
#include <cmath>

namespace spectrast::test {
namespace {

using i128 = __int128;

constexpr int64_t kOne = 256;
// The D3D/Vulkan standard 4x pattern, in 1/16 pixel.
constexpr int kPattern4[4][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};

i128 cross(SubpixelPoint p, SubpixelPoint q, int64_t sx, int64_t sy) {
  return i128(q.x - p.x) * (sy - p.y) - i128(q.y - p.y) * (sx - p.x);
}

// Is edge p->q (of a triangle with third vertex r) a top or a left edge, in y-down coordinates?
bool top_or_left(SubpixelPoint p, SubpixelPoint q, SubpixelPoint r) {
  if (p.y == q.y) return r.y > p.y;  // horizontal: top when the triangle lies below
  // Non-horizontal: left when r lies to the right of the line at r's height, i.e. when
  // r.x > p.x + (q.x - p.x) * (r.y - p.y) / (q.y - p.y).
  const i128 lhs = i128(r.x - p.x) * (q.y - p.y);
  const i128 rhs = i128(q.x - p.x) * (r.y - p.y);
  return (q.y > p.y) ? lhs > rhs : lhs < rhs;
}

}  // namespace

SubpixelPoint reference_snap(float x, float y) {
  std::fesetround(FE_TONEAREST);
  return {static_cast<int64_t>(std::nearbyint(double{x} * kOne)),
          static_cast<int64_t>(std::nearbyint(double{y} * kOne))};
}

void reference_rasterize(const SubpixelPoint v[3], int32_t width, int32_t height, int32_t samples,
                         const std::function<void(int32_t, int32_t, int)>& hit) {
  const i128 area = cross(v[0], v[1], v[2].x, v[2].y);
  if (area == 0) return;
  const int64_t xmin = std::min({v[0].x, v[1].x, v[2].x}),
                xmax = std::max({v[0].x, v[1].x, v[2].x});
  const int64_t ymin = std::min({v[0].y, v[1].y, v[2].y}),
                ymax = std::max({v[0].y, v[1].y, v[2].y});
  const int64_t px0 = std::max<int64_t>(0, xmin / kOne - 2);
  const int64_t py0 = std::max<int64_t>(0, ymin / kOne - 2);
  const int64_t px1 = std::min<int64_t>(width, xmax / kOne + 2);
  const int64_t py1 = std::min<int64_t>(height, ymax / kOne + 2);
  bool tl[3];
  for (int i = 0; i < 3; ++i) tl[i] = top_or_left(v[i], v[(i + 1) % 3], v[(i + 2) % 3]);
  const int sign = area > 0 ? 1 : -1;
  for (int64_t py = py0; py < py1; ++py) {
    for (int64_t px = px0; px < px1; ++px) {
      for (int s = 0; s < samples; ++s) {
        const int64_t sx = px * kOne + 128 + (samples == 4 ? kPattern4[s][0] * 16 : 0);
        const int64_t sy = py * kOne + 128 + (samples == 4 ? kPattern4[s][1] * 16 : 0);
        bool inside = true;
        for (int i = 0; i < 3 && inside; ++i) {
          const i128 e = cross(v[i], v[(i + 1) % 3], sx, sy) * sign;
          inside = e > 0 || (e == 0 && tl[i]);
        }
        if (inside) hit(static_cast<int32_t>(px), static_cast<int32_t>(py), s);
      }
    }
  }
}

double distance_to_edges(const SubpixelPoint v[3], int64_t sx, int64_t sy) {
  double best = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const SubpixelPoint p = v[i], q = v[(i + 1) % 3];
    const double e = static_cast<double>(cross(p, q, sx, sy));
    const double len = std::hypot(double(q.x - p.x), double(q.y - p.y));
    if (len > 0) best = std::min(best, std::fabs(e) / len);
  }
  return best;
}

}  // namespace spectrast::test
