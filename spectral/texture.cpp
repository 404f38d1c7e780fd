#include "spectral/texture.h"

namespace spectrast::spectral {
namespace {

bool finite(float v) {
  return v - v == 0.0f;
}

float floor_f(float v) {
  if (!(v > -8388608.0f && v < 8388608.0f)) return v;  // |v| >= 2^23: an integer already
  const float t = float(int32_t(v));
  return t > v ? t - 1 : t;
}

// The coordinate reduced to one period of its wrap (repeat: [0, 1), mirrored: [0, 2)) or to a
// range that clamps alike, so that scaling by the level's size cannot overflow an int.
float reduce(float c, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::kRepeat:
      return c - floor_f(c);
    case TextureWrap::kMirroredRepeat:
      return c - 2 * floor_f(c / 2);
    case TextureWrap::kClampToEdge:
      break;
  }
  return c < -1 ? -1 : (c > 2 ? 2 : c);
}

// Texel index i of a row or column of n texels, wrapped (OpenGL 4.6 table 8.20). reduce() keeps
// i within a step of one period, so no division is needed: repeat takes i in [-1, n], mirrored
// repeat [-1, 2n].
int32_t wrap_index(int32_t i, int32_t n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::kRepeat:
      return i < 0 ? i + n : (i >= n ? i - n : i);
    case TextureWrap::kMirroredRepeat: {
      const int32_t m = i < 0 ? i + 2 * n : (i >= 2 * n ? i - 2 * n : i);  // [0, 2n)
      return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::kClampToEdge:
      break;
  }
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// The taps of one level, each weighted by `weight`, appended to *f.
void level_taps(const TextureShape& shape, int level, float u, float v, TextureFilter filter,
                float weight, TextureFootprint* f) {
  const TextureLevel& l = shape.level[level];
  const int32_t w = int32_t(l.width), h = int32_t(l.height);
  const TextureWrap ws = shape.sampler.wrap_s, wt = shape.sampler.wrap_t;
  const float x = u * float(w), y = v * float(h);
  const auto row = [&](int32_t j) { return l.first + uint32_t(wrap_index(j, h, wt)) * l.width; };
  const auto column = [&](int32_t i) { return uint32_t(wrap_index(i, w, ws)); };
  if (filter == TextureFilter::kNearest) {
    f->tap[f->count++] = {row(int32_t(floor_f(y))) + column(int32_t(floor_f(x))), weight};
    return;
  }
  const float xs = x - 0.5f, ys = y - 0.5f;
  const float x0 = floor_f(xs), y0 = floor_f(ys);
  const float a = xs - x0, b = ys - y0;
  const uint32_t i0 = column(int32_t(x0)), i1 = column(int32_t(x0) + 1);
  const uint32_t j0 = row(int32_t(y0)), j1 = row(int32_t(y0) + 1);
  f->tap[f->count++] = {j0 + i0, weight * (1 - a) * (1 - b)};
  f->tap[f->count++] = {j0 + i1, weight * a * (1 - b)};
  f->tap[f->count++] = {j1 + i0, weight * (1 - a) * b};
  f->tap[f->count++] = {j1 + i1, weight * a * b};
}

// log2 of a positive finite float, to 1e-5 (freestanding: no libm): the exponent's bits, and
// the mantissa m in [1, 2) by ln m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + s^7/7), s = (m-1)/(m+1)
// <= 1/3, whose first left-out term is below 3e-6.
float log2_positive(float v) {
  uint32_t bits;
  __builtin_memcpy(&bits, &v, sizeof bits);
  int exponent = int((bits >> 23) & 0xff) - 127;
  if (exponent == -127) return log2_positive(v * 16777216.0f) - 24;  // subnormal: scale by 2^24
  bits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  __builtin_memcpy(&m, &bits, sizeof m);
  const float s = (m - 1) / (m + 1), s2 = s * s;
  const float ln = 2 * s * (1 + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7))));
  return float(exponent) + ln * 1.4426950408889634f;
}

}  // namespace

bool make_texture_shape(uint32_t width, uint32_t height, const TextureSampler& sampler,
                        TextureShape* out) {
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) return false;
  *out = {};
  out->sampler = sampler;
  uint32_t w = width, h = height, first = 0;
  for (int k = 0; k < kMaxTextureLevels; ++k) {
    out->level[k] = {w, h, first};
    first += w * h;
    out->level_count = k + 1;
    if (w == 1 && h == 1) break;
    w = (w + 1) / 2, h = (h + 1) / 2;
  }
  out->texel_count = first;
  return true;
}

float texture_lod(const TextureShape& shape, float dudx, float dvdx, float dudy, float dvdy) {
  const float w = float(shape.level[0].width), h = float(shape.level[0].height);
  const float ax = dudx * w, bx = dvdx * h, ay = dudy * w, by = dvdy * h;
  const float rx = ax * ax + bx * bx, ry = ay * ay + by * by;
  const float rho2 = rx > ry ? rx : ry;
  if (!(rho2 > 0) || !finite(rho2)) return rho2 > 0 ? float(kMaxTextureLevels) : -1.0f;
  return 0.5f * log2_positive(rho2);  // log2(rho)
}

TextureFootprint texture_footprint(const TextureShape& shape, float u, float v, float lambda) {
  TextureFootprint f;
  if (!finite(u) || !finite(v) || !(lambda == lambda)) {
    f.tap[f.count++] = {0, 1.0f};
    return f;
  }
  const TextureSampler& s = shape.sampler;
  u = reduce(u, s.wrap_s);
  v = reduce(v, s.wrap_t);
  const int top = shape.level_count - 1;
  if (lambda <= 0 || s.mip == MipFilter::kNone || top == 0) {
    level_taps(shape, 0, u, v, lambda <= 0 ? s.mag : s.min, 1.0f, &f);
    return f;
  }
  if (lambda >= float(top)) {
    level_taps(shape, top, u, v, s.min, 1.0f, &f);
    return f;
  }
  if (s.mip == MipFilter::kNearest) {
    // OpenGL's d = ceil(lambda + 1/2) - 1: the nearest level, halves going down.
    int d = lambda <= 0.5f ? 0 : int(-floor_f(-(lambda + 0.5f))) - 1;
    level_taps(shape, d > top ? top : d, u, v, s.min, 1.0f, &f);
    return f;
  }
  const int d = int(floor_f(lambda));
  const float t = lambda - float(d);
  level_taps(shape, d, u, v, s.min, 1 - t, &f);
  level_taps(shape, d + 1, u, v, s.min, t, &f);
  return f;
}

}  // namespace spectrast::spectral
