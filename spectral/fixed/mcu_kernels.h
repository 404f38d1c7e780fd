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

// True when the Blinn lobe at unit N (Q2.30) and half vector H = (L + V) / 2 (Q2.30, not
// normalised) is certainly 0, decided without normalising H: cos(N, H) = N.H / |H| at most
// lo - 2^-20, where lo is where the cos^n table starts (power_of gives 0 at or below it). The
// kernel's cosine, from normalize_mcu and dot_mcu, is within 2e-8 of cos(N, H) (14 Q2.30 steps,
// mcu_vector.h), far inside the margin of 1024 steps, so it is below lo too and the term is 0:
// the same bits as the full path (tests/spectral/mcu_kernel_test.cpp checks both ways). About
// half of a shiny sphere's pixels end here, for eight multiplies instead of a normalisation.
//   N.H: Q4.60 sum, |N.H| < 2^61; its high word plus one (Q4.28) is an upper bound.
//   |H|^2: below 3 2^60; its high word (Q4.28) a lower bound; (lo - 2^-20)^2 in Q4.28 floored.
//   Both sides of the test are below 2^58, in int64.
inline bool blinn_lobe_is_dark(const Vec3i& n, const Vec3i& h, const PowerTable& power) {
  const int32_t margin = 1 << 10;
  if (power.lo <= margin) return false;
  const int64_t nh = int64_t{n.x} * h.x + int64_t{n.y} * h.y + int64_t{n.z} * h.z;
  const int32_t nh_up = int32_t(nh >> 32) + 1;  // below 2^29 + 1
  if (nh_up <= 0) return true;
  const uint64_t hh =
      uint64_t(int64_t{h.x} * h.x) + uint64_t(int64_t{h.y} * h.y) + uint64_t(int64_t{h.z} * h.z);
  const uint32_t lo = uint32_t(power.lo - margin);
  const uint64_t lo2 = (uint64_t{lo} * lo) >> 32;
  return uint64_t{uint32_t(nh_up)} * uint32_t(nh_up) <= lo2 * (hh >> 32);
}

// The microcontroller tier's vector arithmetic for model_terms (model_terms.h): high-word
// products (mcu_vector.h), cos^n from the material's table, and Blinn's dark-lobe test.
struct McuOps {
  using Vector = Vec3i;
  using Power = PowerTable;
  static int32_t dot(const Vec3i& a, const Vec3i& b) { return dot_mcu(a, b); }
  // R = 2 (N.L) N - L: n c / 2^32 is Q4.28, so 2 n c in Q2.30 is 8 times it; clamped to [-1, 1].
  static Vec3i reflect(const Vec3i& n, const Vec3i& l, int32_t c) {
    const auto component = [c](int32_t n_i, int32_t l_i) {
      return clamp_unit_q30(int64_t{mul_hi(n_i, c)} * 8 - l_i);
    };
    return {component(n.x, l.x), component(n.y, l.y), component(n.z, l.z)};
  }
  // (L + V) / 2, exact, as the fast tier's (its grazing-angle reason holds).
  static Vec3i half_vector(const Vec3i& l, const Vec3i& v) {
    return {halving_add(l.x, v.x), halving_add(l.y, v.y), halving_add(l.z, v.z)};
  }
  static bool lobe_is_dark(const Vec3i& n, const Vec3i& h, const PowerTable& power) {
    return blinn_lobe_is_dark(n, h, power);
  }
  static bool normalize(Vec3i& v) { return normalize_mcu(v); }
  static int32_t lobe(const PowerTable& power, const Vec3i& a, const Vec3i& b) {
    const int32_t c = dot_mcu(a, b);
    return c > 0 ? power_of(power, c) : 0;
  }
};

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
      [&](const Vec3i& l) { return model_terms<kModel, McuOps>(n, l, v, power); });
}

}  // namespace spectrast::spectral::fixed
