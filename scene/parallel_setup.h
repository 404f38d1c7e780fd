// Triangle setup and binning on several threads. The frame's triangles split into consecutive
// shares, each set up and binned by a rasterizer of its own (its own arena) on its own worker;
// the tile pass walks the shares' bins in order (raster::render_tile with parts), which is the
// order one rasterizer would have binned them in, so the frame is the same bit for bit for any
// number of shares. A share's rasterizer also clip-tests and snaps only the range of vertices its
// triangles use.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "platform/thread_pool.h"
#include "raster/rasterizer.h"

namespace spectrast::scene {

class ParallelSetup {
 public:
  // Each share costs a rasterizer's fixed work per frame (its bins emptied, one more bin list per
  // tile to walk), so shares have at least this many triangles; smaller meshes keep one.
  static constexpr uint32_t kMinShareTriangles = 8192;

  // base: the frame's raster state (size, samples, culling, depth); every share's capacities are
  // sized for its own triangles. At most `shares` shares.
  raster::ConfigError init(const raster::RasterConfig& base, const std::vector<uint32_t>& indices,
                           uint32_t vertex_count, unsigned shares);

  // One frame: every share begins a frame and submits its triangles, on the pool's workers. A
  // share that ran out of capacity grows its arena and submits again (up to four times).
  void submit_clip(platform::ThreadPool& pool, const raster::ClipVertex* vertices);
  void submit_window(platform::ThreadPool& pool, const raster::WindowVertex* vertices);

  const raster::Rasterizer* const* rasterizers() const { return rasterizers_.data(); }
  uint32_t count() const { return uint32_t(rasterizers_.size()); }
  const raster::Rasterizer& first() const { return *rasterizers_[0]; }
  const raster::FrameStats& stats() const { return stats_; }  // summed over the shares

 private:
  struct Share {
    uint32_t first_triangle = 0, triangle_count = 0;
    uint32_t first_vertex = 0, vertex_count = 0;
    std::vector<uint32_t> indices;  // its triangles' indices, less first_vertex
    raster::RasterConfig config;
    std::vector<unsigned char> arena;
    raster::Rasterizer rasterizer;
  };
  template <class Vertex>
  void submit(platform::ThreadPool& pool, const Vertex* vertices);

  std::vector<std::unique_ptr<Share>> shares_;
  std::vector<const raster::Rasterizer*> rasterizers_;
  raster::FrameStats stats_;
};

}  // namespace spectrast::scene
