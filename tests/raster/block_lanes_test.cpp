// A block's edge lanes (the SIMD and the one-lane-at-a-time classes, whole blocks and rectangles)
// against the edge functions evaluated directly at each pixel centre in int64, for triangles from a
// few pixels to the whole guard band, where int32 lanes must be refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "raster/block_lanes.h"
#include "raster/setup.h"

namespace spectrast::raster {
namespace {

int64_t biased_edge_at(const TriangleSetup& t, int k, int32_t px, int32_t py) {
  const int64_t sx = int64_t{px} * kSubpixelOne + kSubpixelHalf;
  const int64_t sy = int64_t{py} * kSubpixelOne + kSubpixelHalf;
  return t.c[k] + t.a[k] * sx + t.b[k] * sy;
}

bool fits_int32(int64_t v) {
  return v >= INT32_MIN && v <= INT32_MAX;
}

// Both lane classes against direct evaluation, for the lanes in `wanted`: coverage exactly the
// wanted lanes inside, and every wanted lane's three values.
template <class Int>
void expect_lanes_match(const TriangleSetup& t, int32_t bx, int32_t by, uint32_t wanted) {
  BlockLanes<Int> lanes;  // SIMD where the target has it
  ScalarBlockLanes<Int> scalar;
  const uint32_t covered = lanes.cover(t, bx, by, wanted);
  ASSERT_EQ(scalar.cover(t, bx, by, wanted), covered);
  for (int l = 0; l < kBlockLanes; ++l) {
    if ((wanted >> l & 1u) == 0) continue;
    const int32_t px = bx + l % kBlockPx, py = by + l / kBlockPx;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const int64_t e = biased_edge_at(t, k, px, py);
      ASSERT_EQ(int64_t{lanes.edge(k, l)}, e) << "edge " << k << " at pixel " << px << "," << py;
      ASSERT_EQ(scalar.edge(k, l), lanes.edge(k, l));
      inside = inside && e >= 0;
    }
    EXPECT_EQ((covered >> l) & 1u, inside ? 1u : 0u) << "pixel " << px << "," << py;
  }
  EXPECT_EQ(covered & ~wanted, 0u);
}

// The whole block, then a rectangle of it (as a small triangle's box asks for).
template <class Int>
void expect_lanes_match(const TriangleSetup& t, int32_t bx, int32_t by, std::mt19937& rng) {
  expect_lanes_match<Int>(t, bx, by, 0xffffu);
  std::uniform_int_distribution<int32_t> lane(0, kBlockPx - 1);
  const int32_t i0 = lane(rng), j0 = lane(rng);
  const int32_t i1 = i0 + 1 + lane(rng) % (kBlockPx - i0),
                j1 = j0 + 1 + lane(rng) % (kBlockPx - j0);
  expect_lanes_match<Int>(t, bx, by, lanes_in_rect(bx, by, bx + i0, by + j0, bx + i1, by + j1));
}

TEST(BlockLanes, EqualTheEdgeFunctionsAtEveryPixelCentre) {
  std::mt19937 rng(11);
  const SetupState state{kMaxViewportPx, kMaxViewportPx, 0, 0};
  // Vertex spreads from a few pixels to the guard band, in subpixels.
  // (96 to 256 pixels straddle the bound of TriangleSetup::lanes_int32.)
  const int32_t spreads[] = {4 * 256,   64 * 256,   96 * 256,          128 * 256,
                             256 * 256, 2048 * 256, kGuardBandPx * 256};
  int int32_blocks = 0, int64_blocks = 0, bound_triangles = 0, unbound_triangles = 0;
  for (int32_t spread : spreads) {
    std::uniform_int_distribution<int32_t> offset(-spread, spread);
    std::uniform_int_distribution<int32_t> centre(0, kMaxViewportPx * 256 - 1);
    for (int n = 0; n < 300; ++n) {
      const int32_t cx = centre(rng), cy = centre(rng);
      SnappedVertex v[3];
      for (auto& p : v) p = {cx + offset(rng), cy + offset(rng), 0.5f, 1.0f};
      TriangleSetup t;
      if (setup_triangle(v, state, &t) != SetupResult::kOk) continue;
      // The setup's once-per-triangle bound: the whole box, blocks aligned, fits int32 when it
      // says so (it may refuse int32 where the box would fit, never the other way round).
      constexpr int32_t kAlign = ~(kBlockPx - 1);
      if (t.lanes_int32) {
        ASSERT_TRUE(lanes_fit_int32(t, t.px0 & kAlign, t.py0 & kAlign,
                                    (t.px1 + kBlockPx - 1) & kAlign,
                                    (t.py1 + kBlockPx - 1) & kAlign));
        ++bound_triangles;
      } else {
        ++unbound_triangles;
      }
      for (int b = 0; b < 8; ++b) {  // blocks inside the box and anywhere in the viewport
        std::uniform_int_distribution<int32_t> bxs(t.px0, t.px1 - 1), bys(t.py0, t.py1 - 1);
        std::uniform_int_distribution<int32_t> any(0, kMaxViewportPx - 1);
        const int32_t bx = (b < 6 ? bxs(rng) : any(rng)) & ~(kBlockPx - 1);
        const int32_t by = (b < 6 ? bys(rng) : any(rng)) & ~(kBlockPx - 1);
        // The int32 decision is exact: refused exactly when some lane's value (biased or
        // unbiased) does not fit.
        bool all_fit = true;
        for (int l = 0; l < kBlockLanes; ++l) {
          for (int k = 0; k < 3; ++k) {
            const int64_t e = biased_edge_at(t, k, bx + l % kBlockPx, by + l / kBlockPx);
            all_fit = all_fit && fits_int32(e) && fits_int32(e + t.bias[k]);
          }
        }
        ASSERT_EQ(lanes_fit_int32(t, bx, by, bx + kBlockPx, by + kBlockPx), all_fit);
        expect_lanes_match<int64_t>(t, bx, by, rng);
        if (all_fit) {
          expect_lanes_match<int32_t>(t, bx, by, rng);
          ++int32_blocks;
        } else {
          ++int64_blocks;
        }
      }
    }
  }
  EXPECT_GT(int32_blocks, 1000);  // both kinds were exercised
  EXPECT_GT(int64_blocks, 1000);
  EXPECT_GT(bound_triangles, 300);  // the setup's bound, both ways
  EXPECT_GT(unbound_triangles, 300);
}

TEST(BlockLanes, RectangleMasksSelectTheLanesInside) {
  EXPECT_EQ(lanes_in_rect(8, 8, 0, 0, 100, 100), 0xffffu);
  EXPECT_EQ(lanes_in_rect(8, 8, 9, 8, 11, 9), 0x6u);        // pixels (1, 0), (2, 0)
  EXPECT_EQ(lanes_in_rect(8, 8, 8, 10, 9, 100), 0x1100u);   // pixels (0, 2), (0, 3)
  EXPECT_EQ(lanes_in_rect(8, 8, 12, 8, 20, 12), 0u);        // beside the block
  EXPECT_EQ(lanes_in_rect(8, 8, 11, 11, 12, 12), 0x8000u);  // its last pixel
}

}  // namespace
}  // namespace spectrast::raster
