// Rendering one tile: walk its bin, find each triangle's covered samples (tile_coverage.h),
// depth-test and shade them in tile-local buffers, then resolve the tile into the frame through
// the Target. What a Shader and a Target
// provide, and the optional hooks they name: tile_contract.h.
//
// Tiles share nothing writable, so any number of threads may render distinct tiles at once and
// the frame is the same bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/depth.h"
#include "raster/fragment_block.h"
#include "raster/rasterizer.h"
#include "raster/sample_pattern.h"
#include "raster/tile_contract.h"
#include "raster/tile_coverage.h"
#include "raster/tile_fragment.h"
#include "raster/tile_resolve.h"

namespace spectrast::raster {

// Bytes of one worker's tile buffers (colour and depth of every sample of a tile), from the
// samples a pixel and the depth format: a constant where those are (a firmware's static buffer).
template <class Color>
constexpr size_t tile_workspace_bytes(int samples_per_pixel, DepthFormat format) {
  const size_t samples = static_cast<size_t>(kTilePx) * kTilePx * samples_per_pixel;
  const size_t depth = format == DepthFormat::kUnorm16 ? 2 : 4;
  return samples * sizeof(Color) + alignof(Color) + samples * depth + 4;
}
template <class Color>
constexpr size_t tile_workspace_bytes(const RasterConfig& config) {
  return tile_workspace_bytes<Color>(config.samples, config.depth_format);
}

// How a render_tile call stands to the tile's other calls. A tile whose triangles do not fit one
// setup may be drawn in passes with one workspace, nothing else rendered between them: kFirst
// clears its colour and depth whether or not it has triangles, each kMore keeps them and adds
// its triangles in submission order, so the tile ends as one kWhole call with all would leave it.
enum class TilePass : uint8_t { kWhole, kFirst, kMore };

namespace detail {

// kDefaultDepth: the config's depth state is the default (kLess, writes on), known at compile
// time, so a covered sample's test is one comparison (render_tile chooses).
template <class Shader, class Target, class Depth, bool kDefaultDepth = false>
class TileJob {
 public:
  using Color = typename Shader::Color;
  using Stored = typename Depth::Stored;

  // parts: rasterizers that set up consecutive shares of one frame's triangles, in submission
  // order, with the same width, height, samples and depth state (one, unless setup ran on
  // several threads).
  TileJob(const Rasterizer* const* parts, uint32_t part_count, uint32_t tile, void* workspace,
          const Shader& shader, Stored* depth_only = nullptr)
      : parts_(parts),
        part_count_(part_count),
        cfg_(parts[0]->config()),
        shader_(shader),
        offsets_(sample_offsets(cfg_.samples)),
        bin_(parts[0]->bin_index(tile)) {
    tx0_ = parts[0]->origin_x() + static_cast<int32_t>(tile % parts[0]->tiles_x()) * kTilePx;
    ty0_ = parts[0]->origin_y() + static_cast<int32_t>(tile / parts[0]->tiles_x()) * kTilePx;
    if (depth_only != nullptr) {  // render_tile_direct: the target keeps the colour
      depth_ = depth_only;
      return;
    }
    const size_t n = static_cast<size_t>(kTilePx) * kTilePx * cfg_.samples;
    uintptr_t p = reinterpret_cast<uintptr_t>(workspace);
    p = (p + alignof(Color) - 1) & ~(uintptr_t{alignof(Color)} - 1);
    color_ = reinterpret_cast<Color*>(p);
    p += n * sizeof(Color);
    p = (p + alignof(Stored) - 1) & ~(uintptr_t{alignof(Stored)} - 1);
    depth_ = reinterpret_cast<Stored*>(p);
  }

  void run(Target& target, TilePass pass) {
    const Color clear = shader_.clear_color();
    bool empty = true;
    for (uint32_t k = 0; k < part_count_; ++k)
      empty = empty && parts_[k]->bins().head(bin_) == kNoChunk;
    if (empty && pass == TilePass::kMore) return;
    if (empty && pass == TilePass::kWhole) {  // no triangle: every pixel is the clear colour
      store_clear(area(), cfg_.samples, shader_, clear, color_, target);
      return;
    }
    const bool resume = pass == TilePass::kMore;
    const size_t n = static_cast<size_t>(kTilePx) * kTilePx * cfg_.samples;
    const Stored clear_depth = Depth::encode(cfg_.depth_clear);
    if constexpr (kDirectTarget) {
      if (cfg_.samples == 1 && !kBlocks && target.shades_direct()) {
        direct_ = &target;
        if (!resume) {
          target.store_fill(area(), clear);
          for (size_t i = 0; i < n; ++i) depth_[i] = clear_depth;
        }
      }
    }
    if (direct_ == nullptr && !resume) {
      for (size_t i = 0; i < n; ++i) {
        color_[i] = clear;
        depth_[i] = clear_depth;
      }
    }
    // Part by part, each bin in its order: the triangles in submission order, as one rasterizer
    // would have binned them, so the frame does not depend on how setup was split.
    for (uint32_t k = 0; k < part_count_; ++k) {
      part_ = parts_[k];
      const BinPool& bins = part_->bins();
      for (uint32_t c = bins.head(bin_); c != kNoChunk; c = bins.chunk(c).next) {
        const BinChunk& chunk = bins.chunk(c);
        for (uint32_t i = 0; i < chunk.count; ++i) {
          t_ = &part_->setup(chunk.setup[i]);
          TileCoverage<TileJob>(*t_, cfg_.samples, offsets_, *this)
              .traverse(tx0_, ty0_, kTilePx, 0x7);
          if constexpr (kBlocks) flush();  // a block holds one triangle's fragments
        }
      }
    }
    if (direct_ == nullptr) resolve_tile(area(), cfg_.samples, shader_, color_, target);
  }

 private:
  friend class TileCoverage<TileJob>;  // hands covered pixels to single_sample_pixel and pixel

  TileArea area() const { return tile_area(tx0_, ty0_, cfg_.width, cfg_.height); }

  // A covered pixel of a one-sample frame, from its biased edge values (unbiased in range:
  // lanes_fit_int32 for int32 values) and its triangle's constants (copied out once per
  // rectangle: after each shading call the compiler would reload them from the setup): depth
  // test, then shading or the shading queue.
  template <class Int>
  void single_sample_pixel(int32_t x, int32_t y, const Int biased[3], const PixelConstants& p) {
    float e[3];
    for (int k = 0; k < 3; ++k) e[k] = edge_to_float(biased[k] + static_cast<Int>(p.bias[k]));
    const size_t base = static_cast<size_t>(y - ty0_) * kTilePx + (x - tx0_);
    const float z = detail::depth_at(p, e[1], e[2]);
    const Stored incoming = Depth::encode(z);
    if (!depth_passes(incoming, depth_[base])) return;
    if (depth_writes()) depth_[base] = incoming;
    float w[3];
    perspective_weights(p, e, w);
    // (fragment_at's own test of clip_poly would read the setup again.)
    const Fragment f = p.clip_poly < 0 ? Fragment{x, y, p.prim, {w[0], w[1], w[2]}, z, 0}
                                       : fragment_at(*part_, *t_, x, y, w, z, 0);
    if constexpr (kBlocks) {
      queue(f, base, 1);
    } else if constexpr (kDirectTarget) {
      if (direct_ != nullptr) {
        direct_->shade_direct(shader_, f);
      } else {
        shade_into(f, &color_[base]);
      }
    } else {
      shade_into(f, &color_[base]);
    }
  }

  // Unbiased edge values at a sample position (int32 subpixels, as sample_rect), in int64.
  void edges_at(int32_t sx, int32_t sy, int64_t e[3]) const {
    const TriangleSetup& t = *t_;
    for (int k = 0; k < 3; ++k)
      e[k] = t.c[k] + t.bias[k] + int64_t{t.a[k]} * sx + int64_t{t.b[k]} * sy;
  }

  float depth_at(float e1, float e2) const { return detail::depth_at(*t_, e1, e2); }
  bool depth_passes(Stored incoming, Stored stored) const {
    if constexpr (kDefaultDepth) return incoming < stored;
    return raster::depth_passes(cfg_.depth_func, incoming, stored);
  }
  bool depth_writes() const { return kDefaultDepth || cfg_.depth_write; }
  template <class Edge>
  Fragment fragment(int32_t x, int32_t y, const Edge e[3], float depth, int sample) const {
    return fragment_from_edges(*part_, *t_, x, y, e, depth, sample);
  }

  static_assert(check_tile_contract<Shader, Target>());
  static constexpr bool kShadesInPlace = shader_hooks<Shader>().shade_to;
  static constexpr bool kBlocks = shader_hooks<Shader>().shade_block;
  static constexpr bool kDirectTarget = target_hooks<Target>().shade_direct;

  void shade_into(const Fragment& f, Color* out) const {
    if constexpr (kShadesInPlace) {
      shader_.shade_to(f, out);
    } else {
      *out = shader_.shade(f);
    }
  }

  // Queues a fragment shaded once for the samples in `passed` at colour_[base ...]. Every
  // fragment of a block is of one triangle (run() flushes after each).
  void queue(const Fragment& f, size_t base, uint32_t passed) {
    const int i = pending_.count;
    pending_.prim = f.prim;
    for (int k = 0; k < 3; ++k) pending_.bary[k][i] = f.bary[k];
    pending_at_[i] = {base, passed};
    if (++pending_.count == kFragmentBlock) flush();
  }
  void flush() {
    if (pending_.count == 0) return;
    Color shaded[kFragmentBlock];
    shader_.shade_block(pending_, shaded);
    if (cfg_.samples == 1) {
      for (int i = 0; i < pending_.count; ++i) color_[pending_at_[i].base] = shaded[i];
    } else {
      for (int i = 0; i < pending_.count; ++i) {
        for (int s = 0; s < cfg_.samples; ++s) {
          if ((pending_at_[i].passed & (1u << s)) != 0) color_[pending_at_[i].base + s] = shaded[i];
        }
      }
    }
    pending_.count = 0;
  }

  // A pixel of a multisampled frame (one sample per pixel takes single_sample_block).
  void pixel(int32_t x, int32_t y, uint32_t covered) {
    const int32_t cx = x * kSubpixelOne + kSubpixelHalf;  // < 2^20 (sample_rect)
    const int32_t cy = y * kSubpixelOne + kSubpixelHalf;
    const int samples = cfg_.samples;
    const size_t base = (static_cast<size_t>(y - ty0_) * kTilePx + (x - tx0_)) * samples;
    int64_t e[4][3];
    float z[4];
    uint32_t passed = 0;
    for (int s = 0; s < samples; ++s) {
      if ((covered & (1u << s)) == 0) continue;
      edges_at(cx + offsets_[s].dx, cy + offsets_[s].dy, e[s]);
      z[s] = depth_at(edge_to_float(e[s][1]), edge_to_float(e[s][2]));
      const Stored incoming = Depth::encode(z[s]);
      if (!depth_passes(incoming, depth_[base + s])) continue;
      passed |= 1u << s;
      if (depth_writes()) depth_[base + s] = incoming;
    }
    if (passed == 0) return;
    if (cfg_.shading_rate == ShadingRate::kPerSample) {
      for (int s = 0; s < samples; ++s) {
        if ((passed & (1u << s)) != 0) shade_into(fragment(x, y, e[s], z[s], s), &color_[base + s]);
      }
      return;
    }
    // Once per pixel: at the centre when the triangle covers it, else at the first covered
    // sample (centroid-style), so attributes are never extrapolated beyond the triangle.
    int64_t centre[3];
    edges_at(cx, cy, centre);
    const bool centre_inside =
        ((centre[0] - t_->bias[0]) | (centre[1] - t_->bias[1]) | (centre[2] - t_->bias[2])) >= 0;
    int first = 0;
    while ((covered & (1u << first)) == 0) ++first;
    const Fragment f =
        centre_inside ? fragment(x, y, centre,
                                 depth_at(edge_to_float(centre[1]), edge_to_float(centre[2])), 0)
                      : fragment(x, y, e[first], z[first], 0);
    if constexpr (kBlocks) {
      queue(f, base, passed);
      return;
    }
    const int shaded = __builtin_ctz(passed);
    shade_into(f, &color_[base + shaded]);
    for (int s = shaded + 1; s < samples; ++s) {
      if ((passed & (1u << s)) != 0) color_[base + s] = color_[base + shaded];
    }
  }

  const Rasterizer* const* parts_;
  uint32_t part_count_;
  const RasterConfig& cfg_;
  const Shader& shader_;
  const SampleOffset* offsets_;
  uint32_t bin_;                      // the frame's bin of the tile (Rasterizer::bin_index)
  const Rasterizer* part_ = nullptr;  // the rasterizer that set up t_
  const TriangleSetup* t_ = nullptr;
  Target* direct_ = nullptr;  // the target fragments go straight to, when it takes them
  int32_t tx0_ = 0, ty0_ = 0;
  Color* color_ = nullptr;
  Stored* depth_ = nullptr;
  struct Slot {
    size_t base;
    uint32_t passed;
  };
  FragmentBlock pending_;
  Slot pending_at_[kBlocks ? kFragmentBlock : 1];
};

}  // namespace detail

// Renders tile `tile` (0 .. tile_count() - 1) of the frame that `part_count` rasterizers set up
// in consecutive shares, in submission order (TileJob), using `workspace`, which must hold
// tile_workspace_bytes<Shader::Color>(config) bytes and belong to this call alone.
template <class Shader, class Target>
void render_tile(const Rasterizer* const* parts, uint32_t part_count, uint32_t tile,
                 void* workspace, const Shader& shader, Target& target,
                 TilePass pass = TilePass::kWhole) {
  const RasterConfig& c = parts[0]->config();
  if (c.depth_format == DepthFormat::kUnorm16) {
    detail::TileJob<Shader, Target, DepthUnorm16>(parts, part_count, tile, workspace, shader)
        .run(target, pass);
  } else if (c.depth_func == DepthFunc::kLess && c.depth_write) {
    detail::TileJob<Shader, Target, DepthFloat32, true>(parts, part_count, tile, workspace, shader)
        .run(target, pass);
  } else {
    detail::TileJob<Shader, Target, DepthFloat32>(parts, part_count, tile, workspace, shader)
        .run(target, pass);
  }
}

// The same for a frame that one rasterizer set up.
template <class Shader, class Target>
void render_tile(const Rasterizer& r, uint32_t tile, void* workspace, const Shader& shader,
                 Target& target, TilePass pass = TilePass::kWhole) {
  const Rasterizer* const parts[1] = {&r};
  render_tile(parts, 1, tile, workspace, shader, target, pass);
}

// Bytes of one tile's depth buffer alone (render_tile_direct's).
constexpr size_t tile_depth_bytes(const RasterConfig& config) {
  return static_cast<size_t>(kTilePx) * kTilePx * config.samples *
         (config.depth_format == DepthFormat::kUnorm16 ? 2 : 4);
}

// render_tile for one sample a pixel and a target that takes fragments straight from the tile
// job (shades_direct() true, checked): the tile has no colour buffer, only `depth`
// (tile_depth_bytes, aligned for a float), its own, so a tile drawn in passes (TilePass) with
// other tiles between them keeps its depth in it.
template <class Shader, class Target>
void render_tile_direct(const Rasterizer& r, uint32_t tile, void* depth, const Shader& shader,
                        Target& target, TilePass pass = TilePass::kWhole) {
  const Rasterizer* const parts[1] = {&r};
  const RasterConfig& c = r.config();
  static_assert(
      target_hooks<Target>().shade_direct,
      "render_tile_direct needs a target that takes fragments straight from the tile job");
  static_assert(!shader_hooks<Shader>().shade_block,
                "a block-shading shader keeps colours in the tile");
  if (c.samples != 1 || !target.shades_direct()) return;  // the tile would need its colour buffer
  if (c.depth_format == DepthFormat::kUnorm16) {
    detail::TileJob<Shader, Target, DepthUnorm16>(parts, 1, tile, nullptr, shader,
                                                  static_cast<DepthUnorm16::Stored*>(depth))
        .run(target, pass);
  } else if (c.depth_func == DepthFunc::kLess && c.depth_write) {
    detail::TileJob<Shader, Target, DepthFloat32, true>(parts, 1, tile, nullptr, shader,
                                                        static_cast<DepthFloat32::Stored*>(depth))
        .run(target, pass);
  } else {
    detail::TileJob<Shader, Target, DepthFloat32>(parts, 1, tile, nullptr, shader,
                                                  static_cast<DepthFloat32::Stored*>(depth))
        .run(target, pass);
  }
}

}  // namespace spectrast::raster
