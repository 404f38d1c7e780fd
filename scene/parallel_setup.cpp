#include "scene/parallel_setup.h"

#include <algorithm>
#include <type_traits>

namespace spectrast::scene {

raster::ConfigError ParallelSetup::init(const raster::RasterConfig& base,
                                        const std::vector<uint32_t>& indices, uint32_t vertex_count,
                                        unsigned shares) {
  const uint32_t triangles = uint32_t(indices.size() / 3);
  uint32_t count = std::max(1u, std::min<uint32_t>(shares, triangles / kMinShareTriangles));
  shares_.clear();
  rasterizers_.clear();
  for (uint32_t s = 0; s < count; ++s) {
    auto share = std::make_unique<Share>();
    share->first_triangle = uint32_t(uint64_t{triangles} * s / count);
    share->triangle_count = uint32_t(uint64_t{triangles} * (s + 1) / count) - share->first_triangle;
    const auto first = indices.begin() + 3 * size_t(share->first_triangle);
    const auto last = first + 3 * size_t(share->triangle_count);
    // Out-of-range indices stay out of range after rebasing, so the rasterizer still rejects them.
    uint32_t lo = vertex_count, hi = 0;
    for (auto i = first; i != last; ++i) {
      if (*i < vertex_count) lo = std::min(lo, *i), hi = std::max(hi, *i + 1);
    }
    if (lo >= hi) lo = hi = 0;
    share->first_vertex = lo;
    share->vertex_count = hi - lo;
    for (auto i = first; i != last; ++i) share->indices.push_back(*i < vertex_count ? *i - lo : *i);
    share->config = base;
    raster::size_for_scene(share->config, share->vertex_count, share->triangle_count,
                           raster::kTilePx);
    share->arena.resize(raster::Rasterizer::arena_bytes(share->config));
    const raster::ConfigError e =
        share->rasterizer.init(share->config, share->arena.data(), share->arena.size());
    if (e != raster::ConfigError::kOk) return e;
    rasterizers_.push_back(&share->rasterizer);
    shares_.push_back(std::move(share));
  }
  return raster::ConfigError::kOk;
}

template <class Vertex>
void ParallelSetup::submit(platform::ThreadPool& pool, const Vertex* vertices) {
  pool.run(uint32_t(shares_.size()), [&](unsigned, uint32_t s) {
    Share& share = *shares_[s];
    // A frame that does not fit the arena is reported by the rasterizer; on a host the answer is
    // a bigger arena and the same share again.
    for (int attempt = 0;; ++attempt) {
      raster::Rasterizer& r = share.rasterizer;
      r.begin_frame();
      const Vertex* v = vertices + share.first_vertex;
      if constexpr (std::is_same_v<Vertex, raster::ClipVertex>) {
        r.submit_clip(v, share.vertex_count, share.indices.data(), share.triangle_count,
                      share.first_triangle);
      } else {
        r.submit_window(v, share.vertex_count, share.indices.data(), share.triangle_count,
                        share.first_triangle);
      }
      if (r.stats().complete() || attempt == 4) break;
      share.config.bin_chunks *= 4;
      share.config.max_triangles *= 2;
      share.config.max_clipped *= 4;
      share.arena.assign(raster::Rasterizer::arena_bytes(share.config), 0);
      r.init(share.config, share.arena.data(), share.arena.size());
    }
  });
  stats_ = {};
  for (const auto& share : shares_) stats_ += share->rasterizer.stats();
}

void ParallelSetup::submit_clip(platform::ThreadPool& pool, const raster::ClipVertex* vertices) {
  submit(pool, vertices);
}

void ParallelSetup::submit_window(platform::ThreadPool& pool,
                                  const raster::WindowVertex* vertices) {
  submit(pool, vertices);
}

}  // namespace spectrast::scene
