// The vertex pass's shortcut past its plane tests (Rasterizer::outcode): most vertices of a
// frame lie inside the viewport, and for the clip-space viewport (submit_clip) a few exact
// comparisons prove that every plane's computed value is non-negative, so the outcode is 0
// without its seven multiply-adds.
#pragma once

namespace spectrast::raster {

// Clip-space w below this is treated as behind the eye: keeps 1/w finite and bounded.
inline constexpr double kMinW = 1e-6;

// True only where every plane test of outcode() passes, for a finite p and the planes
// build_planes makes for a symmetric viewport (sides h (w +- x) and h' (w +- y), h, h' > 0):
//   W:     fl(1 w - kMinW) < 0 exactly when w < kMinW (a rounded difference keeps its sign);
//   near:  fl(1 z + 0) = z;   far: fl(-z + w) < 0 exactly when w < z;
//   sides: with |x| < fl((1 - 2^-30) w) the exact h (x + w) is above h w 2^-31, and the two
//          products' and the sum's roundings move it by under h w 2^-52: the computed value is
//          positive, not outside (the guard planes lie beyond the sides; outcode() skips them).
// Anything else takes the full tests. tests/raster/unit_test.cpp checks it against the sums.
inline bool inside_symmetric_viewport(const double p[4]) {
  const double w = p[3], side = w * (1 - 0x1p-30);
  // |x| < side is x < side and -x < side exactly (fabs is exact); the larger of |x| and |y| is
  // below side when both are.
  const double ax = __builtin_fabs(p[0]), ay = __builtin_fabs(p[1]);
  return w >= kMinW && p[2] >= 0 && p[2] <= w && (ax > ay ? ax : ay) < side;
}

}  // namespace spectrast::raster
