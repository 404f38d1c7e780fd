// The microcontroller tier of the baked kernels: the fast tier's tables (BakedMaterial,
// PowerTable, Lights) and Q8.24 output, with int32 shading inputs (interpolate_mcu) and the
// high-word vector arithmetic of mcu_vector.h, so a pixel's lighting is 32-bit multiplies and
// adds. Integer arithmetic only: the same bits on every architecture. Its error against the
// reference is in docs/accuracy.md; against the exact tier, tests/spectral/mcu_kernel_test.cpp.
//
// Materials sharper than kMcuMaxShininessQ8 take the fast tier's kernel on the same inputs: past
// it, this tier's cosine error (mcu_vector.h) times n would exceed the cos^n table's own.
#pragma once

#include <cstdint>

#include "spectral/fixed/fast_kernels.h"
#include "spectral/fixed/mcu_light_sum.h"
#include "spectral/fixed/mcu_vector.h"

namespace spectrast::spectral::fixed {

// n = 1024 in Q24.8: n times the cosines' 2e-8 stays below the cos^n table's 3.3e-5.
inline constexpr uint32_t kMcuMaxShininessQ8 = 1024u << 8;

struct McuInput {
  Vec3i position;  // Q16.16 world units (point lights)
  Vec3i normal;    // any scale
  Vec3i to_eye;    // eye - position, Q16.16
};

// sum_k w_k v_k >> 30 with Q2.30 weights (as interpolate_fast rounds it), in int32. Positions
// (Q16.16, within +-16384 units) and normals (Q2.30) are below 2^30, so each product is below
// 2^61 and the int64 sum below 2^63 for any weights; for a sample inside the triangle the weights
// are its barycentrics (sum |w_k| <= 1 and a rounding) and the result is below 2^30, so no check
// is needed. (Other weights would wrap modulo 2^32 in the conversion, never overflow.)
inline Vec3i interpolate_mcu(const int32_t w[3], const Vec3i& a, const Vec3i& b, const Vec3i& c) {
  const auto mix = [w](int32_t p, int32_t q, int32_t r) {
    return int32_t((int64_t{w[0]} * p + int64_t{w[1]} * q + int64_t{w[2]} * r) >> 30);
  };
  return {mix(a.x, b.x, c.x), mix(a.y, b.y, c.y), mix(a.z, b.z, c.z)};
}

// The kernel's inputs from an interpolated position and normal and the eye (Q16.16, within the
// same +-16384 units: the difference fits int32; it is taken modulo 2^32, which is exact then).
inline McuInput mcu_input(const Vec3i& position, const Vec3i& normal, const Vec3& eye) {
  const auto to = [](int64_t e, int32_t p) { return int32_t(uint32_t(int32_t(e)) - uint32_t(p)); };
  return {position, normal, {to(eye.x, position.x), to(eye.y, position.y), to(eye.z, position.z)}};
}
// The same from the host renderer's ShadingInput (FixedPlan::shade): its position and normal came
// from interpolate_mcu (FixedPlan::interpolate), so they are int32 values and this is the
// firmware's input exactly.
inline McuInput mcu_input(const ShadingInput& in) {
  const Vec3i p{int32_t(in.position.x), int32_t(in.position.y), int32_t(in.position.z)};
  return mcu_input(p, narrow(in.normal), in.eye);
}

// floor((a + b) / 2) in int32, without the 64-bit sum: a + b = 2 (a & b) + (a ^ b) (two's
// complement), and the arithmetic shift floors. Three instructions on a Cortex-M, two with a
// constant operand.
inline int32_t halving_add(int32_t a, int32_t b) {
  return (a & b) + ((a ^ b) >> 1);
}

// cos(N, H) in Q2.30 for unit N (Q2.30) and the half vector h = (L + V) / 2 at any length, not
// normalised: H scaled to the top (scale_to_top, so a short H at a grazing mirror angle keeps its
// 31 bits), then N.H over |H| from the square sum's reciprocal root, where normalising H and
// taking N.H would cost three more products and a dot. 0 when N.H <= 0 or H = 0 (L = -V).
//   t = H scaled: |t| in [2^30, 2^31.8); N.t exact in int64, |N.t| < 2^61.8; its high word
//   d < 2^29.8, so 2 d fits int32.
//   |t|^2 = 2^64 x (or 2^62 x), x in [1/4, 1), y = rsqrt_mcu = 2^30 / sqrt(x) within 4e-9;
//   cos = N.t / (2^30 |t|), in Q2.30 d y / 2^30 (or / 2^29): 2 (or 4) mul_hi(2 d, y).
// Within 10 Q2.30 steps (9e-9) of cos(N, H) for an exact unit N (tests/spectral/mcu_kernel_test).
inline int32_t cos_to_half_vector(const Vec3i& n, const Vec3i& h) {
  int32_t t[3];
  if (!scale_to_top(h, t)) return 0;
  const int64_t nt = int64_t{n.x} * t[0] + int64_t{n.y} * t[1] + int64_t{n.z} * t[2];
  if (nt <= 0) return 0;
  const uint64_t len2 = square_sum(t);
  const uint32_t hi = uint32_t(len2 >> 32);
  const bool low = hi < (1u << 30);
  const uint32_t s = low ? (hi << 2 | uint32_t(len2) >> 30) : hi;
  int32_t y = int32_t(rsqrt_mcu(s));
  y ^= y >> 31;  // 2^31 (x = 1/4) as INT32_MAX, as normalize_mcu
  const int32_t d = int32_t(nt >> 32);
  const int32_t c = int32_t(uint32_t(mul_hi(d << 1, y)) << (low ? 2 : 1));
  return c > kOne30 ? kOne30 : c;
}

template <Model kModel>
inline FixedTerms mcu_terms(const Vec3i& n, const Vec3i& l, const Vec3i& v,
                            const PowerTable& power) {
  const int32_t c = dot_mcu(n, l);
  if (c <= 0) return {0, 0};
  if constexpr (kModel == Model::kLambert) {
    return {c, 0};
  } else if constexpr (kModel == Model::kPhong) {
    // R = 2 (N.L) N - L: n c / 2^32 is Q4.28, so 2 n c in Q2.30 is 8 times it; clamped to [-1, 1].
    const auto reflect = [c](int32_t n_i, int32_t l_i) {
      const int64_t r = int64_t{mul_hi(n_i, c)} * 8 - l_i;
      return clamp_unit_q30(r);
    };
    const Vec3i r{reflect(n.x, l.x), reflect(n.y, l.y), reflect(n.z, l.z)};
    const int32_t cr = dot_mcu(r, v);
    return {c, cr > 0 ? power_of(power, cr) : 0};
  } else {
    // H from the vector (L + V) / 2, exact, as the fast tier (its grazing-angle reason holds).
    const Vec3i h{halving_add(l.x, v.x), halving_add(l.y, v.y), halving_add(l.z, v.z)};
    const int32_t ch = cos_to_half_vector(n, h);
    return {c, ch > 0 ? power_of(power, ch) : 0};
  }
}

template <Model kModel, BakedSpecular kSpec, bool kDiffuse, LightSet kLights = LightSet::kAny,
          class Material = BakedMaterial>  // sum_lights's
Rgb24 shade_baked_mcu(const McuInput& in, const Material& m, const PowerTable& power,
                      const Lights& lights) {
  if (kModel != Model::kLambert && m.shininess_q8 > kMcuMaxShininessQ8) {
    const Vec3 p{in.position.x, in.position.y, in.position.z};
    const ShadingInput fast{p,
                            {in.normal.x, in.normal.y, in.normal.z},
                            {p.x + in.to_eye.x, p.y + in.to_eye.y, p.z + in.to_eye.z}};
    return shade_baked_fast<kModel, kSpec, kDiffuse, kLights, Material>(fast, m, power, lights);
  }
  Vec3i n = in.normal, v = in.to_eye;
  if (!normalize_mcu(n) || !normalize_mcu(v)) return {0, 0, 0};
  return sum_lights<McuSum, kSpec, kDiffuse, kLights>(
      {in.position.x, in.position.y, in.position.z}, m, lights,
      [&](const Vec3i& l) { return mcu_terms<kModel>(n, l, v, power); });
}

}  // namespace spectrast::spectral::fixed
