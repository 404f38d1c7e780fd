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

// N.H and |H|^2 of a unit N (Q2.30) and a half vector H = (L + V) / 2 (Q2.30, not normalised),
// exact in 64 bits (Q4.60): |N.H| < 2^61 and |H|^2 < 3 2^60. The Blinn lobe's dark test and its
// cosine both take them, so H is never normalised.
struct HalfProducts {
  int64_t nh;
  uint64_t hh;
};
inline HalfProducts half_products(const Vec3i& n, const Vec3i& h) {
  return {
      int64_t{n.x} * h.x + int64_t{n.y} * h.y + int64_t{n.z} * h.z,
      uint64_t(int64_t{h.x} * h.x) + uint64_t(int64_t{h.y} * h.y) + uint64_t(int64_t{h.z} * h.z)};
}

// True when the Blinn lobe is certainly 0, decided from N.H and |H|^2: cos(N, H) = N.H / |H| at
// most lo - 2^-20, where lo is where the cos^n table starts (power_of gives 0 at or below it).
// blinn_cos_mcu is within 12 Q2.30 steps of N.H / |H| (below), far inside the margin of 1024
// steps, so it is below lo too and the term is 0: the same bits as taking the cosine
// (tests/spectral/mcu_kernel_test.cpp checks both ways). About half of a shiny sphere's pixels
// end here.
//   N.H: its high word plus one (Q4.28) is an upper bound, below 2^29 + 1.
//   |H|^2: its high word (Q4.28) a lower bound; (lo - 2^-20)^2 in Q4.28 floored.
//   Both sides of the test are below 2^58, in int64.
inline bool blinn_lobe_is_dark(const HalfProducts& p, const PowerTable& power) {
  const int32_t margin = 1 << 10;
  if (power.lo <= margin) return false;
  const int32_t nh_up = int32_t(p.nh >> 32) + 1;
  if (nh_up <= 0) return true;
  const uint32_t lo = uint32_t(power.lo - margin);
  const uint64_t lo2 = (uint64_t{lo} * lo) >> 32;
  return uint64_t{uint32_t(nh_up)} * uint32_t(nh_up) <= lo2 * (p.hh >> 32);
}

// cos(N, H) = N.H / |H| in Q2.30 from the two products and one reciprocal square root, clamped
// to 1 as dot_mcu; 0 where N.H <= 0 (the lobe's 0) or H = 0 (L = -V).
//   s: the even shift that puts |H|^2 << s in [2^62, 2^64); x = its high word, in [2^30, 2^32),
//      so |H| 2^30 = sqrt(x / 2^32) 2^(32 - s/2) and y = rsqrt_mcu(x) = 2^30 / sqrt(x / 2^32).
//   N.H << s/2 <= 2^30 sqrt(|H|^2 << s) (1 + 6 2^-30) < 2^62 (Cauchy-Schwarz, |N| within six
//      steps of 1): no overflow, and H's length, however short, costs no precision.
//   cos in Q2.30 = (N.H << s/2) y / 2^62 = 4 mul_hi((N.H << s/2) >> 32, y).
// Error against N.H / |H| of the integer vectors: the high word's truncation 2 steps, mul_hi's
// 4, rsqrt_mcu's 4e-9 relative 4.3, x's truncated low word 0.5: within 12 steps (tested).
// |H|^2 in [2^58, 2^62) (|H| at least half a unit: L and V within 120 degrees of each other,
// nearly every lit pixel) has s = 2 or 4, and takes both shifts as constants: a variable 64-bit
// shift is a dozen instructions on a 32-bit core. The same bits as the general case.
inline int32_t blinn_cos_mcu(const HalfProducts& p) {
  if (p.nh <= 0 || p.hh == 0) return 0;
  uint32_t x;     // (|H|^2 << s) >> 32
  int32_t nh_hi;  // (N.H << s/2) >> 32
  if (p.hh >= (uint64_t{1} << 58) && p.hh < (uint64_t{1} << 62)) {
    const bool wide = p.hh >= (uint64_t{1} << 60);  // s = 2, else 4
    x = wide ? uint32_t(p.hh >> 30) : uint32_t(p.hh >> 28);
    nh_hi = wide ? int32_t(p.nh >> 31) : int32_t(p.nh >> 30);
  } else {
    const int s = __builtin_clzll(p.hh) & ~1;
    x = uint32_t((p.hh << s) >> 32);
    nh_hi = int32_t((p.nh << (s / 2)) >> 32);
  }
  int32_t y = int32_t(rsqrt_mcu(x));
  y ^= y >> 31;                        // y = 2^31 as INT32_MAX, as normalize_mcu
  const int32_t c = mul_hi(nh_hi, y);  // Q4.28
  return c >= (1 << 28) ? kOne30 : c << 2;
}

// The microcontroller tier's vector arithmetic for model_terms (model_terms.h): high-word
// products (mcu_vector.h), cos^n from the material's table, and Blinn's lobe from N.H and |H|^2
// (its dark test, then its cosine without normalising H).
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
  static int32_t lobe(const PowerTable& power, const Vec3i& a, const Vec3i& b) {
    const int32_t c = dot_mcu(a, b);
    return c > 0 ? power_of(power, c) : 0;
  }
  static int32_t half_lobe(const PowerTable& power, const Vec3i& n, const Vec3i& h) {
    const HalfProducts p = half_products(n, h);
    if (blinn_lobe_is_dark(p, power)) return 0;
    const int32_t c = blinn_cos_mcu(p);
    return c > 0 ? power_of(power, c) : 0;
  }
};

// The kernel past its inputs' normalisation: n and v unit vectors in Q2.30 (normalize_mcu's),
// for a material within kMcuMaxShininessQ8. For a caller that knows more about its normals than
// shade_baked_mcu does (the firmware component's 16-bit ones) and normalises them itself.
template <Model kModel, BakedSpecular kSpec, bool kDiffuse, LightSet kLights, class Material>
Rgb24 shade_baked_mcu_unit(const Vec3i& position, const Vec3i& n, const Vec3i& v, const Material& m,
                           const PowerTable& power, const Lights& lights) {
  const auto terms = [&](const Vec3i& l) { return model_terms<kModel, McuOps>(n, l, v, power); };
  if constexpr (kLights == LightSet::kWithDomes) {
    return sum_lights<McuSum, kSpec, kDiffuse, kLights>(
        {position.x, position.y, position.z}, m, lights, terms, dome_of<kModel>(n, v, m.dome));
  } else {
    return sum_lights<McuSum, kSpec, kDiffuse, kLights>({position.x, position.y, position.z}, m,
                                                        lights, terms);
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
  return shade_baked_mcu_unit<kModel, kSpec, kDiffuse, kLights>(in.position, n, v, m, power,
                                                                lights);
}

}  // namespace spectrast::spectral::fixed
