// Test plumbing: run the tile rasterizer on a frame and record, per sample, how many fragments hit
// it and which primitives they came from.
#pragma once

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "platform/parallel_render.h"
#include "raster/rasterizer.h"

namespace spectrast::test {

// Per-sample hit counts and an order-independent digest of the primitives that hit.
struct Hits {
  int32_t width = 0, height = 0, samples = 1;
  std::vector<uint32_t> count;
  std::vector<uint64_t> prims;  // sum of mix(prim) over the hits

  Hits(int32_t w, int32_t h, int32_t s)
      : width(w), height(h), samples(s), count(size_t(w) * h * s), prims(size_t(w) * h * s) {}
  size_t index(int32_t x, int32_t y, int s) const { return (size_t(y) * width + x) * samples + s; }
  void add(int32_t x, int32_t y, int s, uint32_t prim) {
    ++count[index(x, y, s)];
    prims[index(x, y, s)] += mix(prim);
  }
  static uint64_t mix(uint32_t prim) {
    uint64_t z = prim + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    return z ^ (z >> 27);
  }
};

// Shades every sample (depth test off) and records it; writes nothing to the frame.
struct CountingShader {
  using Color = uint8_t;
  Hits* hits;
  Color clear_color() const { return 0; }
  Color shade(const raster::Fragment& f) const {
    hits->add(f.x, f.y, f.sample, f.prim);
    return 1;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct NullTarget {
  template <class Color>
  void store(int32_t, int32_t, const Color&) {}
};

inline raster::RasterConfig counting_config(int32_t width, int32_t height, int32_t samples) {
  raster::RasterConfig c;
  c.width = width;
  c.height = height;
  c.samples = samples;
  c.shading_rate = raster::ShadingRate::kPerSample;
  c.depth_func = raster::DepthFunc::kAlways;
  c.depth_write = false;
  c.max_vertices_per_submit = 1u << 17;
  c.max_triangles = 1u << 17;
  c.bin_chunks = 1u << 16;
  return c;
}

// Owns a rasterizer with its arena, and renders frames with any shader on `threads` threads.
class TestRasterizer {
 public:
  explicit TestRasterizer(const raster::RasterConfig& config, unsigned threads = 1)
      : arena_(raster::Rasterizer::arena_bytes(config)), pool_(threads) {
    status_ = rasterizer_.init(config, arena_.data(), arena_.size());
  }
  raster::ConfigError status() const { return status_; }
  raster::Rasterizer& rasterizer() { return rasterizer_; }
  const raster::FrameStats& stats() const { return rasterizer_.stats(); }

  template <class Shader, class Target>
  void render(const Shader& shader, Target& target) {
    platform::TileWorkspaces<typename Shader::Color> ws(rasterizer_.config(), pool_.size());
    platform::render_frame(rasterizer_, pool_, ws, shader, target);
  }

  Hits count_window(const std::vector<raster::WindowVertex>& v, const std::vector<uint32_t>& idx) {
    rasterizer_.begin_frame();
    rasterizer_.submit_window(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3),
                              0);
    return count();
  }
  Hits count_clip(const std::vector<raster::ClipVertex>& v, const std::vector<uint32_t>& idx) {
    rasterizer_.begin_frame();
    rasterizer_.submit_clip(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3), 0);
    return count();
  }
  Hits count() {
    EXPECT_EQ(stats().submitted, stats().accounted()) << "a triangle went uncounted";
    const raster::RasterConfig& c = rasterizer_.config();
    Hits hits(c.width, c.height, c.samples);
    CountingShader shader{&hits};
    NullTarget target;
    render(shader, target);
    return hits;
  }

 private:
  std::vector<unsigned char> arena_;
  raster::Rasterizer rasterizer_;
  platform::ThreadPool pool_;
  raster::ConfigError status_;
};

}  // namespace spectrast::test
