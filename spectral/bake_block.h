// The baked kernels over a block of points at once: the fragments one triangle covers in a
// rasterizer block, in structure-of-arrays form, so that the compiler turns each loop into SIMD
// (SSE2 on x86-64, NEON on aarch64) where the one-point kernels (bake.h) stay scalar. The terms
// are shade_baked's; cos^n comes from the branch-free ln and exp below instead of libm's, which
// neither vectorise nor inline. Results agree with shade_baked within 2e-5 relative
// (tests/spectral/block_kernel_test.cpp); every operation is IEEE single precision, so they are
// the same bits on every architecture and at any vector width.
#pragma once

#include <cstdint>
#include <cstring>

#include "spectral/bake.h"

namespace spectrast::spectral {

inline constexpr int kShadingBlock = 16;  // points per call, at most

struct ShadingBlock {
  int count = 0;
  float px[kShadingBlock], py[kShadingBlock], pz[kShadingBlock];  // world positions
  float nx[kShadingBlock], ny[kShadingBlock], nz[kShadingBlock];  // normals, any length
  float ex = 0, ey = 0, ez = 0;                                   // the eye, shared
};

struct XyzBlock {
  float x[kShadingBlock], y[kShadingBlock], z[kShadingBlock];
};

namespace block {

inline uint32_t bits_of(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline float float_of(uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// 2 atanh(u) / (2u) for |u| <= 1/3: the odd series to u^15 (relative truncation < 2e-9).
inline float atanh_series(float u2) {
  return 1.0f + u2 * (1.0f / 3 +
                      u2 * (1.0f / 5 +
                            u2 * (1.0f / 7 +
                                  u2 * (1.0f / 9 +
                                        u2 * (1.0f / 11 + u2 * (1.0f / 13 + u2 * (1.0f / 15)))))));
}

// ln(1 - x) for x in (0, 1), both cases of log_one_minus (geometry_terms.h) without a branch:
//   x < 1/2:  -2 atanh(u), u = x / (2 - x)
//   x >= 1/2: 1 - x = m 2^e exactly (Sterbenz), m in [1, 2): e ln 2 + 2 atanh(u), u = (m-1)/(m+1)
inline float log_one_minus(float x) {
  constexpr float kLn2 = 0.693147180559945309f;
  const uint32_t y = bits_of(1.0f - x);
  const float e = float(int32_t(y >> 23) - 127);
  const float m = float_of((y & 0x7fffffu) | 0x3f800000u);
  const bool small = x < 0.5f;
  const float u = small ? x / (2.0f - x) : (m - 1.0f) / (m + 1.0f);
  const float two_atanh = 2.0f * u * atanh_series(u * u);
  return small ? -two_atanh : e * kLn2 + two_atanh;
}

// e^t for t <= 0: 2^k 2^f with k the integer nearest t log2(e) and |f| <= 1/2, 2^f = e^(f ln 2)
// by Taylor to degree 7 (truncation below 6e-9). Zero once 2^k leaves the normal range; the
// result is then below 1.2e-38.
inline float exp_nonpositive(float t) {
  constexpr float kLog2e = 1.44269504088896341f, kLn2 = 0.693147180559945309f;
  float z = t * kLog2e;
  z = z < -127.0f ? -127.0f : z;
  const int32_t k = -int32_t(0.5f - z);   // nearest integer, for z <= 0
  const float g = (z - float(k)) * kLn2;  // |g| <= ln(2) / 2
  const float p =
      1.0f +
      g * (1.0f + g * (0.5f + g * (1.0f / 6 +
                                   g * (1.0f / 24 +
                                        g * (1.0f / 120 + g * (1.0f / 720 + g * (1.0f / 5040)))))));
  const float scale = float_of(uint32_t(k + 127) << 23);
  return k < -126 ? 0.0f : p * scale;
}

// cos^n from 1 - cos, as pow_from_one_minus(float, float).
inline float pow_from_one_minus(float one_minus, float n) {
  const float x = one_minus <= 0.0f ? 0.5f : (one_minus >= 1.0f ? 0.5f : one_minus);
  const float r = exp_nonpositive(n * log_one_minus(x));
  return one_minus <= 0.0f ? 1.0f : (one_minus >= 1.0f ? 0.0f : r);
}

// v / |v| in place for every lane; valid[i] = 0 where |v| is zero or not finite (the lane's
// vector is then meaningless, and the kernels select zero for it). Written as selects the
// vectoriser can turn into masks: a squared length below the smallest normal float is taken
// as that (a denormal length is no direction), NaN compares false.
inline void normalize(int count, float* __restrict x, float* __restrict y, float* __restrict z,
                      float* __restrict valid) {
  constexpr float kSmallest = 1.17549435e-38f, kLargest = 3.40282347e38f;
  for (int i = 0; i < count; ++i) {
    const float len2 = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
    const float safe = len2 > kSmallest ? len2 : kSmallest;
    const float inv = 1.0f / __builtin_sqrtf(safe);
    x[i] *= inv, y[i] *= inv, z[i] *= inv;
    valid[i] = ((len2 > 0.0f) & (len2 <= kLargest)) ? 1.0f : 0.0f;
  }
}

}  // namespace block

// shade_baked (bake.h) for every point of the block: out gets each point's XYZ.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
void shade_baked_block(const ShadingBlock& in, const BakedMaterial& m,
                       const PreparedLights<float>& lights, XyzBlock* out) {
  const int count = in.count;
  float nx[kShadingBlock], ny[kShadingBlock], nz[kShadingBlock], n_ok[kShadingBlock];
  float vx[kShadingBlock], vy[kShadingBlock], vz[kShadingBlock], v_ok[kShadingBlock];
  for (int i = 0; i < count; ++i) {
    nx[i] = in.nx[i], ny[i] = in.ny[i], nz[i] = in.nz[i];
    vx[i] = in.ex - in.px[i], vy[i] = in.ey - in.py[i], vz[i] = in.ez - in.pz[i];
    out->x[i] = out->y[i] = out->z[i] = 0.0f;
  }
  block::normalize(count, nx, ny, nz, n_ok);
  block::normalize(count, vx, vy, vz, v_ok);
  const float shininess = float(m.shininess);
  for (uint32_t li = 0; li < lights.count; ++li) {
    const PreparedLight<float>& light = lights.light[li];
    float lx[kShadingBlock], ly[kShadingBlock], lz[kShadingBlock], atten[kShadingBlock];
    float l_ok[kShadingBlock];
    for (int i = 0; i < count; ++i) {
      if (light.type == LightType::kDirectional) {
        lx[i] = light.to_light.x, ly[i] = light.to_light.y, lz[i] = light.to_light.z;
      } else {
        lx[i] = light.position.x - in.px[i];
        ly[i] = light.position.y - in.py[i];
        lz[i] = light.position.z - in.pz[i];
      }
    }
    if (light.type == LightType::kDirectional) {
      for (int i = 0; i < count; ++i) atten[i] = 1.0f, l_ok[i] = 1.0f;
    } else {
      for (int i = 0; i < count; ++i) {
        const float r2 = lx[i] * lx[i] + ly[i] * ly[i] + lz[i] * lz[i];
        atten[i] = 1.0f / (r2 > 0.0f ? r2 : 1.0f);
      }
      block::normalize(count, lx, ly, lz, l_ok);
    }
    float cos_lit[kShadingBlock], cd[kShadingBlock], cs[kShadingBlock];
    for (int i = 0; i < count; ++i) {
      const float cos_in = nx[i] * lx[i] + ny[i] * ly[i] + nz[i] * lz[i];
      const bool lit = (cos_in > 0.0f) & (n_ok[i] * v_ok[i] * l_ok[i] > 0.0f);
      float specular = 0.0f;
      if constexpr (kModel == Model::kPhong) {
        // R = 2 (N.L) N - L; cos^n of the angle between R and V, from |R - V|^2 / 2.
        const float rx = nx[i] * (2.0f * cos_in) - lx[i], ry = ny[i] * (2.0f * cos_in) - ly[i],
                    rz = nz[i] * (2.0f * cos_in) - lz[i];
        const float rv = rx * vx[i] + ry * vy[i] + rz * vz[i];
        const float dx = rx - vx[i], dy = ry - vy[i], dz = rz - vz[i];
        float one_minus = 0.5f * (dx * dx + dy * dy + dz * dz);
        one_minus = one_minus > 1.0f ? 1.0f : one_minus;
        specular = rv > 0.0f ? block::pow_from_one_minus(one_minus, shininess) : 0.0f;
      } else if constexpr (kModel == Model::kBlinn) {
        float hx = lx[i] + vx[i], hy = ly[i] + vy[i], hz = lz[i] + vz[i];
        const float h2 = hx * hx + hy * hy + hz * hz;
        const bool h_ok = (h2 > 0.0f) & (h2 <= 3.40282347e38f);  // L = -V: no half vector
        const float inv = 1.0f / __builtin_sqrtf(h2 > 1.17549435e-38f ? h2 : 1.17549435e-38f);
        hx *= inv, hy *= inv, hz *= inv;
        const float nh = nx[i] * hx + ny[i] * hy + nz[i] * hz;
        const float dx = nx[i] - hx, dy = ny[i] - hy, dz = nz[i] - hz;
        float one_minus = 0.5f * (dx * dx + dy * dy + dz * dz);
        one_minus = one_minus > 1.0f ? 1.0f : one_minus;
        specular = (h_ok & (nh > 0.0f)) ? block::pow_from_one_minus(one_minus, shininess) : 0.0f;
      }
      cos_lit[i] = lit ? cos_in : 0.0f;
      cd[i] = lit ? cos_in * atten[i] : 0.0f;
      cs[i] = lit ? specular * atten[i] : 0.0f;
    }
    const BakedPair& p = m.pair[li];
    if constexpr (kDiffuse) {
      for (int i = 0; i < count; ++i) {
        out->x[i] += cd[i] * p.kd[0], out->y[i] += cd[i] * p.kd[1], out->z[i] += cd[i] * p.kd[2];
      }
    }
    if constexpr (kSpec == BakedSpecular::kConstant) {
      for (int i = 0; i < count; ++i) {
        out->x[i] += cs[i] * p.ks[0], out->y[i] += cs[i] * p.ks[1], out->z[i] += cs[i] * p.ks[2];
      }
    } else if constexpr (kSpec == BakedSpecular::kTable) {
      for (int i = 0; i < count; ++i) {  // a gather: scalar
        const float u = cos_lit[i] * (kBakedTableSize - 1);
        int j = int(u);
        j = j > kBakedTableSize - 2 ? kBakedTableSize - 2 : j;
        const float f = u - float(j);
        const float* a = p.table[j];
        const float* b = p.table[j + 1];
        out->x[i] += cs[i] * (a[0] + f * (b[0] - a[0]));
        out->y[i] += cs[i] * (a[1] + f * (b[1] - a[1]));
        out->z[i] += cs[i] * (a[2] + f * (b[2] - a[2]));
      }
    }
  }
}

}  // namespace spectrast::spectral
