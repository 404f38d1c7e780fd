#include "raster/clip.h"

namespace spectrast::raster {
namespace {

double distance(const ClipPlane& plane, const ClipPoint& p) {
  return plane.coef[0] * p.pos[0] + plane.coef[1] * p.pos[1] + plane.coef[2] * p.pos[2] +
         plane.coef[3] * p.pos[3] + plane.bias;
}

ClipPoint interpolate(const ClipPoint& inside, double d_inside, const ClipPoint& outside,
                      double d_outside) {
  const double t = d_inside / (d_inside - d_outside);  // d_inside >= 0 > d_outside: t in [0, 1]
  ClipPoint r;
  for (int i = 0; i < 4; ++i) r.pos[i] = inside.pos[i] + t * (outside.pos[i] - inside.pos[i]);
  for (int i = 0; i < 3; ++i) r.bary[i] = inside.bary[i] + t * (outside.bary[i] - inside.bary[i]);
  return r;
}

}  // namespace

int clip_triangle(const ClipPoint in[3], const ClipPlane* planes, uint32_t plane_mask,
                  ClipPoint out[kMaxClipPoints]) {
  ClipPoint buffer[2][kMaxClipPoints];
  int count = 3;
  for (int i = 0; i < 3; ++i) buffer[0][i] = in[i];
  int current = 0;
  for (int p = 0; p < kMaxClipPlanes && count > 0; ++p) {
    if ((plane_mask & (1u << p)) == 0) continue;
    const ClipPoint* src = buffer[current];
    ClipPoint* dst = buffer[current ^ 1];
    int written = 0;
    for (int i = 0; i < count; ++i) {
      const ClipPoint& a = src[i];
      const ClipPoint& b = src[(i + 1) % count];
      const double da = distance(planes[p], a);
      const double db = distance(planes[p], b);
      const bool a_in = da >= 0;
      const bool b_in = db >= 0;
      if (a_in) dst[written++] = a;
      if (a_in != b_in) {
        dst[written++] = a_in ? interpolate(a, da, b, db) : interpolate(b, db, a, da);
      }
    }
    count = written < 3 ? 0 : written;
    current ^= 1;
  }
  for (int i = 0; i < count; ++i) out[i] = buffer[current][i];
  return count;
}

}  // namespace spectrast::raster
