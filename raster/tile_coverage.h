// Which samples of a tile one set-up triangle covers: the hierarchy (tile -> ... -> 4x4 blocks)
// with trivial accept and reject per edge, and the four ways a covered region is walked, each
// handing its covered pixels to the tile job (tile_renderer.h), which tests depth and shades:
//
//   path                 | when                                          | hands over
//   ---------------------+-----------------------------------------------+----------------------
//   rows                 | one sample, the rectangle's edge values all   | each covered pixel
//                        | int32 and no SIMD lanes (kRowScan)            | and its biased edges
//   block lanes          | one sample otherwise (block_lanes.h: a block's| the same
//                        | coverage as a lane mask)                      |
//   whole pixels         | several samples, every edge accepted          | pixel, all samples
//   partial block        | several samples, a 4x4 block some edges cross | pixel, its sample mask
//
// A Sink provides single_sample_pixel<Int>(x, y, const Int biased[3], const PixelConstants&)
// and pixel(x, y, uint32_t sample_mask).
#pragma once

#include <cstdint>

#include "raster/block_lanes.h"
#include "raster/sample_pattern.h"
#include "raster/setup.h"
#include "raster/tile_fragment.h"

namespace spectrast::raster::detail {

template <class Sink>
class TileCoverage {
 public:
  TileCoverage(const TriangleSetup& t, int32_t samples, const SampleOffset* offsets, Sink& sink)
      : t_(t), samples_(samples), offsets_(offsets), sink_(sink) {}

  // The square [x0, x0 + size)^2 of the tile, for the edges in the mask `edges` (bit k: edge k
  // not yet accepted for the whole square).
  void traverse(int32_t x0, int32_t y0, int32_t size, uint32_t edges) {
    const TriangleSetup& t = t_;
    const int32_t rx0 = x0 > t.px0 ? x0 : t.px0, ry0 = y0 > t.py0 ? y0 : t.py0;
    const int32_t rx1 = x0 + size < t.px1 ? x0 + size : t.px1;
    const int32_t ry1 = y0 + size < t.py1 ? y0 + size : t.py1;
    if (rx0 >= rx1 || ry0 >= ry1) return;
    if (samples_ == 1 && rx1 - rx0 <= kDirectScanPx && ry1 - ry0 <= kDirectScanPx) {
      single_sample_rect(rx0, ry0, rx1, ry1);
      return;
    }
    if (size > kBlockPx) {
      // The triangle's box meets one quadrant only: that child clamps to the same rectangle, so
      // its edge tests would repeat this node's exactly. Skip to it (small triangles skip most
      // levels this way).
      const int32_t half = size / 2, mx = x0 + half, my = y0 + half;
      if ((rx1 <= mx || rx0 >= mx) && (ry1 <= my || ry0 >= my)) {
        traverse(rx0 >= mx ? mx : x0, ry0 >= my ? my : y0, half, edges);
        return;
      }
    }
    const SampleRect rect = sample_rect(rx0, ry0, rx1, ry1, sample_reach(samples_));
    for (int k = 0; k < 3; ++k) {
      if ((edges & (1u << k)) == 0) continue;
      if (edge_max(t, k, rect) < 0) return;                // trivial reject
      if (edge_min(t, k, rect) >= 0) edges &= ~(1u << k);  // trivial accept of this edge
    }
    if (samples_ == 1 && (edges == 0 || size == kBlockPx)) {
      single_sample_rect(rx0, ry0, rx1, ry1);
      return;
    }
    const uint32_t all_samples = (1u << samples_) - 1;
    if (edges == 0) {
      for (int32_t y = ry0; y < ry1; ++y) {
        for (int32_t x = rx0; x < rx1; ++x) sink_.pixel(x, y, all_samples);
      }
    } else if (size == kBlockPx) {
      if (t.fits_int32) {
        partial_block<int32_t>(rx0, ry0, rx1, ry1, edges);
      } else {
        partial_block<int64_t>(rx0, ry0, rx1, ry1, edges);
      }
    } else {
      const int32_t half = size / 2;
      traverse(x0, y0, half, edges);
      traverse(x0 + half, y0, half, edges);
      traverse(x0, y0 + half, half, edges);
      traverse(x0 + half, y0 + half, half, edges);
    }
  }

 private:
  // One sample per pixel: a triangle whose box (in this tile) is at most this wide and high goes
  // straight to its blocks' lane tests, without the hierarchy's accept and reject tests, which
  // for small triangles cost more than the blocks they would skip; large triangles lose a little
  // (docs/performance-log.md).
  static constexpr int32_t kDirectScanPx = 16;
  // Small rectangles by rows rather than blocks on targets without SIMD lanes (the block lanes
  // pay three 64-bit evaluations and a mask per block; a row scan pays them once per rectangle).
  static constexpr bool kRowScan = !kSimdBlockLanes;

  // One sample per pixel: the rectangle's pixels, each handed over where all three edges hold.
  // Where every edge value of the rectangle's blocks fits int32 (small triangles:
  // lanes_fit_int32, decided once) and the target has no SIMD lanes, its rows are stepped in
  // 32-bit adds from one 64-bit evaluation per edge; else block by block, each block's coverage
  // as lanes (block_lanes.h), with the int32 decision per block where the rectangle's fails.
  // The triangle's pixel constants are copied out once per rectangle, so the compiler may keep
  // them in registers across the sink's shading calls instead of reloading them from the setup.
  void single_sample_rect(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    constexpr int32_t kAlign = ~(kBlockPx - 1);
    const int32_t bx0 = x0 & kAlign, by0 = y0 & kAlign;
    const bool all_int32 =
        t_.lanes_int32 ||
        lanes_fit_int32(t_, bx0, by0, (x1 + kBlockPx - 1) & kAlign, (y1 + kBlockPx - 1) & kAlign);
    const PixelConstants pc(t_);
    if (kRowScan && all_int32) {
      single_sample_rows(x0, y0, x1, y1, pc);
      return;
    }
    for (int32_t by = by0; by < y1; by += kBlockPx) {
      for (int32_t bx = bx0; bx < x1; bx += kBlockPx) {
        const uint32_t lanes = lanes_in_rect(bx, by, x0, y0, x1, y1);
        if (all_int32 || lanes_fit_int32(t_, bx, by, bx + kBlockPx, by + kBlockPx)) {
          single_sample_block<int32_t>(bx, by, lanes, pc);
        } else {
          single_sample_block<int64_t>(bx, by, lanes, pc);
        }
      }
    }
  }

  // Rows of the rectangle, every edge value in int32 (the caller checked): the steps wrap modulo
  // 2^32 as the block lanes' do, and each pixel's values are exact.
  void single_sample_rows(int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                          const PixelConstants& pc) {
    LaneSteps<uint32_t> edge[3];
    for (int k = 0; k < 3; ++k) edge[k] = lane_steps<int32_t>(t_, k, x0, y0);
    const auto inside = [](const uint32_t e[3]) {
      return static_cast<int32_t>(e[0] | e[1] | e[2]) >= 0;
    };
    for (int32_t y = y0; y < y1; ++y) {
      uint32_t e[3] = {edge[0].origin, edge[1].origin, edge[2].origin};
      for (int k = 0; k < 3; ++k) edge[k].origin += edge[k].step_y;
      // A row of a triangle is one run of pixels (each edge holds on a half-line of x): step to
      // it, then hand it over, and the row ends where the run does.
      int32_t x = x0;
      for (; x < x1 && !inside(e); ++x)
        for (int k = 0; k < 3; ++k) e[k] += edge[k].step_x;
      for (; x < x1 && inside(e); ++x) {
        const int32_t biased[3] = {static_cast<int32_t>(e[0]), static_cast<int32_t>(e[1]),
                                   static_cast<int32_t>(e[2])};
        sink_.single_sample_pixel(x, y, biased, pc);
        for (int k = 0; k < 3; ++k) e[k] += edge[k].step_x;
      }
    }
  }

  template <class Int>
  void single_sample_block(int32_t bx, int32_t by, uint32_t lanes, const PixelConstants& pc) {
    BlockLanes<Int> edges;
    for (lanes = edges.cover(t_, bx, by, lanes); lanes != 0; lanes &= lanes - 1) {
      const int l = __builtin_ctz(lanes);
      const Int biased[3] = {edges.edge(0, l), edges.edge(1, l), edges.edge(2, l)};
      sink_.single_sample_pixel(bx + l % kBlockPx, by + l / kBlockPx, biased, pc);
    }
  }

  // Coverage of a block that some edges cross, sample by sample. Int is int32_t only when the
  // setup proved that every value of a crossing edge inside a block fits (limits.h); edges
  // accepted for the whole block are not evaluated at all.
  template <class Int>
  void partial_block(int32_t x0, int32_t y0, int32_t x1, int32_t y1, uint32_t edges) {
    const TriangleSetup& t = t_;
    Int origin[3] = {0, 0, 0}, step_x[3] = {0, 0, 0}, step_y[3] = {0, 0, 0};
    Int sample_dx[3][4] = {};
    const int32_t sx = x0 * kSubpixelOne + kSubpixelHalf;  // < 2^20 (sample_rect)
    const int32_t sy = y0 * kSubpixelOne + kSubpixelHalf;
    for (int k = 0; k < 3; ++k) {
      if ((edges & (1u << k)) == 0) continue;
      origin[k] = static_cast<Int>(t.c[k] + int64_t{t.a[k]} * sx + int64_t{t.b[k]} * sy);
      step_x[k] = static_cast<Int>(t.a[k] * kSubpixelOne);
      step_y[k] = static_cast<Int>(t.b[k] * kSubpixelOne);
      for (int s = 0; s < samples_; ++s) {
        sample_dx[k][s] = static_cast<Int>(t.a[k] * offsets_[s].dx + t.b[k] * offsets_[s].dy);
      }
    }
    for (int32_t j = 0; j < y1 - y0; ++j) {
      for (int32_t i = 0; i < x1 - x0; ++i) {
        uint32_t mask = 0;
        for (int s = 0; s < samples_; ++s) {
          Int inside = 0;  // sign bit set when any crossing edge is negative
          for (int k = 0; k < 3; ++k) {
            inside |= static_cast<Int>(origin[k] + step_y[k] * j + step_x[k] * i + sample_dx[k][s]);
          }
          mask |= (inside >= 0 ? 1u : 0u) << s;
        }
        if (mask != 0) sink_.pixel(x0 + i, y0 + j, mask);
      }
    }
  }

  const TriangleSetup& t_;
  const int32_t samples_;
  const SampleOffset* offsets_;
  Sink& sink_;
};

}  // namespace spectrast::raster::detail
