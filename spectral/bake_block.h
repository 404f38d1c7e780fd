// The baked kernels over a block of points at once: the fragments one triangle covers in a
// rasterizer block, in structure-of-arrays form, shaded four lanes at a time (lanes.h: SSE2 on
// x86-64, NEON on aarch64) where the one-point kernels (bake.h) stay scalar. The terms
// are shade_baked's; cos^n comes from the branch-free ln and exp below instead of libm's, which
// neither vectorise nor inline. Results agree with shade_baked within 2e-5 relative
// (tests/spectral/block_kernel_test.cpp); every operation is IEEE single precision, so they are
// the same bits on every architecture and at any vector width.
#pragma once

#include <cstdint>
#include <cstring>

#include "spectral/bake.h"
#include "spectral/lanes.h"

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

using lanes::as_signed;
using lanes::as_unsigned;
using lanes::bits_of;
using lanes::broadcast;
using lanes::float_of;

// Each formula below is written once for F = float (a point) and F = lanes::Floats (four lanes
// at once), with the same operations in the same order, so a lane is the point's bits.

// 2 atanh(u) / (2u) for |u| <= 1/3: the odd series to u^15 (relative truncation < 2e-9).
template <class F>
inline F atanh_series(F u2) {
  return 1.0f + u2 * (1.0f / 3 +
                      u2 * (1.0f / 5 +
                            u2 * (1.0f / 7 +
                                  u2 * (1.0f / 9 +
                                        u2 * (1.0f / 11 + u2 * (1.0f / 13 + u2 * (1.0f / 15)))))));
}

// ln(1 - x) for x in (0, 1), both cases of log_one_minus (geometry_terms.h) without a branch:
//   x < 1/2:  -2 atanh(u), u = x / (2 - x)
//   x >= 1/2: 1 - x = m 2^e exactly (Sterbenz), m in [1, 2): e ln 2 + 2 atanh(u), u = (m-1)/(m+1)
template <class F>
inline F log_one_minus(F x) {
  constexpr float kLn2 = 0.693147180559945309f;
  const auto y = bits_of(1.0f - x);
  const F e = lanes::to_float(as_signed(y >> 23) - 127);
  const F m = float_of((y & 0x7fffffu) | 0x3f800000u);
  const auto small = x < 0.5f;
  const F u = lanes::select(small, x / (2.0f - x), (m - 1.0f) / (m + 1.0f));
  const F two_atanh = 2.0f * u * atanh_series(u * u);
  return lanes::select(small, -two_atanh, e * kLn2 + two_atanh);
}

// e^t for t <= 0: 2^k 2^f with k the integer nearest t log2(e) and |f| <= 1/2, 2^f = e^(f ln 2)
// by Taylor to degree 7 (truncation below 6e-9). Zero once 2^k leaves the normal range; the
// result is then below 1.2e-38.
template <class F>
inline F exp_nonpositive(F t) {
  constexpr float kLog2e = 1.44269504088896341f, kLn2 = 0.693147180559945309f;
  F z = t * kLog2e;
  z = lanes::select(z < -127.0f, broadcast<F>(-127.0f), z);
  const auto k = -lanes::truncate(0.5f - z);    // nearest integer, for z <= 0
  const F g = (z - lanes::to_float(k)) * kLn2;  // |g| <= ln(2) / 2
  const F p =
      1.0f +
      g * (1.0f + g * (0.5f + g * (1.0f / 6 +
                                   g * (1.0f / 24 +
                                        g * (1.0f / 120 + g * (1.0f / 720 + g * (1.0f / 5040)))))));
  const F scale = float_of(as_unsigned(k + 127) << 23);
  return lanes::select(k < -126, broadcast<F>(0.0f), p * scale);
}

// cos^n from 1 - cos, as pow_from_one_minus(float, float), in two steps: ln cos (of a stand-in
// where 1 - cos is 0 or 1, whose cos^n is exact without it), then cos^n.
template <class F>
inline F log_cos(F one_minus) {
  const F half = broadcast<F>(0.5f);
  return log_one_minus(
      lanes::select(one_minus <= 0.0f, half, lanes::select(one_minus >= 1.0f, half, one_minus)));
}
template <class F>
inline F pow_from_log(F one_minus, float n, F log_cos) {
  const F r = exp_nonpositive(n * log_cos);
  return lanes::select(one_minus <= 0.0f, broadcast<F>(1.0f),
                       lanes::select(one_minus >= 1.0f, broadcast<F>(0.0f), r));
}
template <class F>
inline F pow_from_one_minus(F one_minus, float n) {
  return pow_from_log(one_minus, n, log_cos(one_minus));
}

// v / |v| in place; 1 where |v| is non-zero and finite, else 0 (the vector is then meaningless,
// and the kernels select zero for it). A squared length below the smallest normal float is
// taken as that (a denormal length is no direction); NaN compares false.
template <class F>
inline F normalize(F& x, F& y, F& z) {
  constexpr float kSmallest = 1.17549435e-38f, kLargest = 3.40282347e38f;
  const F len2 = x * x + y * y + z * z;
  const F safe = lanes::select(len2 > kSmallest, len2, broadcast<F>(kSmallest));
  const F inv = 1.0f / lanes::sqrt(safe);
  x *= inv, y *= inv, z *= inv;
  return lanes::select((len2 > 0.0f) & (len2 <= kLargest), broadcast<F>(1.0f), broadcast<F>(0.0f));
}

// 1 - cos of the specular lobe's angle for unit n, v, l (cos_in = n.l), and where the lobe
// exists (its cos^n is zero elsewhere): Phong's angle between the mirror direction
// R = 2 (N.L) N - L and V, Blinn's between N and the half vector, each from |a - b|^2 / 2, exact
// near cos = 1 where cos^n is steep.
template <Model kModel, class F>
inline F lobe_one_minus(F nx, F ny, F nz, F vx, F vy, F vz, F lx, F ly, F lz, F cos_in,
                        decltype(F{} > 0.0f) & exists) {
  if constexpr (kModel == Model::kPhong) {
    const F rx = nx * (2.0f * cos_in) - lx, ry = ny * (2.0f * cos_in) - ly,
            rz = nz * (2.0f * cos_in) - lz;
    exists = rx * vx + ry * vy + rz * vz > 0.0f;
    const F dx = rx - vx, dy = ry - vy, dz = rz - vz;
    const F one_minus = 0.5f * (dx * dx + dy * dy + dz * dz);
    return lanes::select(one_minus > 1.0f, broadcast<F>(1.0f), one_minus);
  } else {
    static_assert(kModel == Model::kBlinn, "Lambert has no lobe");
    F hx = lx + vx, hy = ly + vy, hz = lz + vz;
    const F h2 = hx * hx + hy * hy + hz * hz;
    const auto h_ok = (h2 > 0.0f) & (h2 <= 3.40282347e38f);  // L = -V: no half vector
    const F inv =
        1.0f / lanes::sqrt(lanes::select(h2 > 1.17549435e-38f, h2, broadcast<F>(1.17549435e-38f)));
    hx *= inv, hy *= inv, hz *= inv;
    exists = h_ok & (nx * hx + ny * hy + nz * hz > 0.0f);
    const F dx = nx - hx, dy = ny - hy, dz = nz - hz;
    const F one_minus = 0.5f * (dx * dx + dy * dy + dz * dz);
    return lanes::select(one_minus > 1.0f, broadcast<F>(1.0f), one_minus);
  }
}

}  // namespace block

// shade_baked (bake.h) for every point of the block, four lanes at a time (the last quad's lanes
// past the count shade zero inputs, which nothing reads): out gets each point's XYZ. Each stage
// runs over every quad before the next begins, so the quads' long dependency chains (square
// roots, divisions, ln and exp) overlap in the core instead of following one another.
// A dome light's terms (dome.h) have no lane form: they are taken lane by lane, from the lanes'
// unit N and V, as the one-point kernel takes them (shade_baked), and added to x, y, z.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse, int kQuads>
void add_dome_lane_by_lane(const PreparedLight<float>& light, const BakedMaterial& m,
                           const BakedPair& p, int quads, const lanes::Floats (&nx)[kQuads],
                           const lanes::Floats (&ny)[kQuads], const lanes::Floats (&nz)[kQuads],
                           const lanes::Floats (&vx)[kQuads], const lanes::Floats (&vy)[kQuads],
                           const lanes::Floats (&vz)[kQuads], const lanes::Floats (&ok)[kQuads],
                           lanes::Floats (&x)[kQuads], lanes::Floats (&y)[kQuads],
                           lanes::Floats (&z)[kQuads]) {
  for (int q = 0; q < quads; ++q) {
    for (int l = 0; l < lanes::kWidth; ++l) {
      if (!(ok[q][l] > 0.0f)) continue;
      const LightTerms t =
          dome_terms<kModel>(V3<float>{nx[q][l], ny[q][l], nz[q][l]}, light.to_light,
                             V3<float>{vx[q][l], vy[q][l], vz[q][l]}, m.dome);
      if (!(t.cos_in > 0)) continue;
      const float cd = float(t.cos_in), cs = float(t.specular);
      float ks[3] = {0, 0, 0};
      if constexpr (kSpec == BakedSpecular::kConstant) {
        ks[0] = p.ks[0], ks[1] = p.ks[1], ks[2] = p.ks[2];
      } else if constexpr (kSpec == BakedSpecular::kTable) {
        baked_table_at(p, float(t.fresnel_cos), ks);
      }
      const float kd = kDiffuse ? cd : 0.0f;
      x[q][l] += kd * p.kd[0] + cs * ks[0];
      y[q][l] += kd * p.kd[1] + cs * ks[1];
      z[q][l] += kd * p.kd[2] + cs * ks[2];
    }
  }
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse>
void shade_baked_block(const ShadingBlock& in, const BakedMaterial& m,
                       const PreparedLights<float>& lights, XyzBlock* out) {
  using lanes::broadcast;
  using lanes::Floats;
  using lanes::Ints;
  using lanes::load;
  constexpr int kQuads = kShadingBlock / lanes::kWidth;
  const int count = in.count, quads = (count + lanes::kWidth - 1) / lanes::kWidth;
  const float shininess = float(m.shininess);
  const Floats zero = {};
  Floats px[kQuads], py[kQuads], pz[kQuads], nx[kQuads], ny[kQuads], nz[kQuads];
  Floats vx[kQuads], vy[kQuads], vz[kQuads], n_v_ok[kQuads], x[kQuads], y[kQuads], z[kQuads];
  for (int q = 0; q < quads; ++q) {
    const int o = q * lanes::kWidth;
    px[q] = load(in.px, o, count), py[q] = load(in.py, o, count), pz[q] = load(in.pz, o, count);
    nx[q] = load(in.nx, o, count), ny[q] = load(in.ny, o, count), nz[q] = load(in.nz, o, count);
    vx[q] = in.ex - px[q], vy[q] = in.ey - py[q], vz[q] = in.ez - pz[q];
    const Floats n_ok = block::normalize(nx[q], ny[q], nz[q]);
    const Floats v_ok = block::normalize(vx[q], vy[q], vz[q]);
    n_v_ok[q] = n_ok * v_ok;
    x[q] = y[q] = z[q] = zero;
  }
  for (uint32_t li = 0; li < lights.count; ++li) {
    const PreparedLight<float>& light = lights.light[li];
    if (light.type == LightType::kDome) {
      add_dome_lane_by_lane<kModel, kSpec, kDiffuse>(light, m, m.pair[li], quads, nx, ny, nz, vx,
                                                     vy, vz, n_v_ok, x, y, z);
      continue;
    }
    Floats lx[kQuads], ly[kQuads], lz[kQuads], atten[kQuads], cos_in[kQuads];
    Ints lit[kQuads];
    for (int q = 0; q < quads; ++q) {
      Floats l_ok;
      if (light.type == LightType::kDirectional) {
        lx[q] = broadcast<Floats>(light.to_light.x), ly[q] = broadcast<Floats>(light.to_light.y);
        lz[q] = broadcast<Floats>(light.to_light.z);
        atten[q] = broadcast<Floats>(1.0f), l_ok = broadcast<Floats>(1.0f);
      } else {
        lx[q] = light.position.x - px[q], ly[q] = light.position.y - py[q];
        lz[q] = light.position.z - pz[q];
        const Floats r2 = lx[q] * lx[q] + ly[q] * ly[q] + lz[q] * lz[q];
        atten[q] = 1.0f / lanes::select(r2 > 0.0f, r2, broadcast<Floats>(1.0f));
        l_ok = block::normalize(lx[q], ly[q], lz[q]);
        if (light.type == LightType::kSpot) {  // as light_direction (kernels.h)
          const Floats c =
              lx[q] * light.to_light.x + ly[q] * light.to_light.y + lz[q] * light.to_light.z;
          atten[q] = atten[q] * spot_falloff(c, light.spot_scale, light.spot_offset);
        }
      }
      cos_in[q] = nx[q] * lx[q] + ny[q] * ly[q] + nz[q] * lz[q];
      lit[q] = (cos_in[q] > 0.0f) & (n_v_ok[q] * l_ok > 0.0f);
    }
    Floats specular[kQuads];
    if constexpr (kModel != Model::kLambert) {
      Floats one_minus[kQuads];
      Ints exists[kQuads];
      for (int q = 0; q < quads; ++q) {
        one_minus[q] = block::lobe_one_minus<kModel>(nx[q], ny[q], nz[q], vx[q], vy[q], vz[q],
                                                     lx[q], ly[q], lz[q], cos_in[q], exists[q]);
      }
      Floats log_cos[kQuads];  // ln cos, for the quads' exponentials in a stage of their own
      for (int q = 0; q < quads; ++q) log_cos[q] = block::log_cos(one_minus[q]);
      for (int q = 0; q < quads; ++q) {
        specular[q] = lanes::select(exists[q],
                                    block::pow_from_log(one_minus[q], shininess, log_cos[q]), zero);
      }
    } else {
      for (int q = 0; q < quads; ++q) specular[q] = zero;
    }
    const BakedPair& p = m.pair[li];
    for (int q = 0; q < quads; ++q) {
      const Floats cd = lanes::select(lit[q], cos_in[q] * atten[q], zero);
      const Floats cs = lanes::select(lit[q], specular[q] * atten[q], zero);
      if constexpr (kDiffuse) {
        x[q] += cd * p.kd[0], y[q] += cd * p.kd[1], z[q] += cd * p.kd[2];
      }
      if constexpr (kSpec == BakedSpecular::kConstant) {
        x[q] += cs * p.ks[0], y[q] += cs * p.ks[1], z[q] += cs * p.ks[2];
      } else if constexpr (kSpec == BakedSpecular::kTable) {
        const Floats cos_lit = lanes::select(lit[q], cos_in[q], zero);
        Floats tx, ty, tz;
        for (int l = 0; l < lanes::kWidth; ++l) {  // a gather: lane by lane
          float k[3];
          baked_table_at(p, cos_lit[l], k);
          tx[l] = k[0], ty[l] = k[1], tz[l] = k[2];
        }
        x[q] += cs * tx, y[q] += cs * ty, z[q] += cs * tz;
      }
    }
  }
  for (int q = 0; q < quads; ++q) {
    const int o = q * lanes::kWidth;
    lanes::store(x[q], out->x, o), lanes::store(y[q], out->y, o), lanes::store(z[q], out->z, o);
  }
}

}  // namespace spectrast::spectral
