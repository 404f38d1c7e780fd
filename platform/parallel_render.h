// Rendering every tile of a frame on a thread pool, each worker with its own tile buffers.
#pragma once

#include <cstdint>
#include <vector>

#include "platform/thread_pool.h"
#include "raster/tile_renderer.h"

namespace spectrast::platform {

// Tile buffers for every worker of a pool, allocated once before the first frame.
template <class Color>
class TileWorkspaces {
 public:
  TileWorkspaces(const raster::RasterConfig& config, unsigned workers)
      : stride_(raster::tile_workspace_bytes<Color>(config)), memory_(stride_ * workers) {}
  void* get(unsigned worker) { return memory_.data() + stride_ * worker; }

 private:
  size_t stride_;
  std::vector<unsigned char> memory_;
};

template <class Shader, class Target>
void render_frame(const raster::Rasterizer& r, ThreadPool& pool,
                  TileWorkspaces<typename Shader::Color>& workspaces, const Shader& shader,
                  Target& target) {
  pool.run(r.tile_count(), [&](unsigned worker, uint32_t tile) {
    raster::render_tile(r, tile, workspaces.get(worker), shader, target);
  });
}

}  // namespace spectrast::platform
