// The rasterizer's memory and frame state: validating a config, laying out the caller's arena,
// starting a frame. (The submit path is rasterizer.cpp.)
#include "raster/arena.h"
#include "raster/rasterizer.h"
#include "raster/sample_pattern.h"

namespace spectrast::raster {

const char* to_string(ConfigError error) {
  switch (error) {
    case ConfigError::kOk:
      return "ok";
    case ConfigError::kViewportSize:
      return "viewport must be 1 to 4096 pixels on each side";
    case ConfigError::kSampleCount:
      return "samples must be 1 or 4";
    case ConfigError::kZeroCapacity:
      return "every capacity must be at least 1";
    case ConfigError::kArenaTooSmall:
      return "arena is smaller than Rasterizer::arena_bytes()";
  }
  return "unknown";
}

ConfigError Rasterizer::validate(const RasterConfig& c) {
  if (c.width < 1 || c.height < 1 || c.width > kMaxViewportPx || c.height > kMaxViewportPx) {
    return ConfigError::kViewportSize;
  }
  if (c.samples != 1 && c.samples != 4) return ConfigError::kSampleCount;
  if (c.max_vertices_per_submit == 0 || c.max_clipped == 0 ||
      (!c.immediate && (c.max_triangles == 0 || c.bin_chunks == 0))) {
    return ConfigError::kZeroCapacity;
  }
  return ConfigError::kOk;
}

size_t Rasterizer::arena_bytes(const RasterConfig& config) {
  if (validate(config) != ConfigError::kOk) return 0;
  Rasterizer measure;
  measure.init(config, nullptr, 0);
  return measure.arena_used_;
}

ConfigError Rasterizer::init(const RasterConfig& config, void* arena_base, size_t arena_size) {
  const ConfigError valid = validate(config);
  if (valid != ConfigError::kOk) return valid;
  config_ = config;
  frame_tiles_x_ = static_cast<uint32_t>((config.width + kTilePx - 1) / kTilePx);
  frame_tiles_y_ = static_cast<uint32_t>((config.height + kTilePx - 1) / kTilePx);
  tiles_x_ = frame_tiles_x_;
  tiles_y_ = frame_tiles_y_;
  setup_state_.width = config.width;
  setup_state_.height = config.height;
  setup_state_.sample_reach = sample_reach(config.samples);
  setup_state_.keep_orientation = static_cast<int8_t>(kept_orientation(config));

  Arena arena(arena_base, arena_size);
  vertex_states_ = arena.take<VertexState>(config.max_vertices_per_submit);
  const bool binned = !config.immediate;
  setups_ = binned ? arena.take<TriangleSetup>(config.max_triangles) : nullptr;
  polygons_ = arena.take<ClipPolygon>(config.max_clipped);
  TileBin* bins = binned ? arena.take<TileBin>(tile_count()) : nullptr;
  BinChunk* chunks = binned ? arena.take<BinChunk>(config.bin_chunks) : nullptr;
  arena_used_ = arena.used();
  if (arena_base == nullptr) return ConfigError::kOk;
  if (arena.failed()) return ConfigError::kArenaTooSmall;
  if (binned) {
    bins_.attach(bins, tile_count(), chunks, config.bin_chunks);
    begin_frame();
  }
  return ConfigError::kOk;
}

void Rasterizer::begin_frame() {
  begin_frame(TileWindow{0, 0, frame_tiles_x_, frame_tiles_y_});
}

bool Rasterizer::begin_frame(const TileWindow& w) {
  if (config_.immediate || w.columns == 0 || w.rows == 0 || w.x0 >= frame_tiles_x_ ||
      w.y0 >= frame_tiles_y_ || w.columns > frame_tiles_x_ - w.x0 ||
      w.rows > frame_tiles_y_ - w.y0) {
    return false;
  }
  tiles_x_ = w.columns;
  tiles_y_ = w.rows;
  window_x0_ = w.x0;
  window_y0_ = w.y0;
  const int32_t x1 = static_cast<int32_t>(w.x0 + w.columns) * kTilePx;
  const int32_t y1 = static_cast<int32_t>(w.y0 + w.rows) * kTilePx;
  set_window(static_cast<int32_t>(w.x0) * kTilePx, static_cast<int32_t>(w.y0) * kTilePx,
             x1 < config_.width ? x1 : config_.width, y1 < config_.height ? y1 : config_.height);
  bins_.clear();
  setup_count_ = 0;
  return true;
}

bool Rasterizer::begin_immediate(const PixelWindow& w, const TriangleSink& sink) {
  if (!config_.immediate || sink.draw == nullptr || w.x0 < 0 || w.y0 < 0 || w.x0 >= w.x1 ||
      w.y0 >= w.y1 || w.x1 > config_.width || w.y1 > config_.height) {
    return false;
  }
  sink_ = sink;
  set_window(w.x0, w.y0, w.x1, w.y1);
  return true;
}

void Rasterizer::set_window(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  origin_x_ = x0;
  origin_y_ = y0;
  offset_window_ = x0 != 0 || y0 != 0;
  windowed_ = offset_window_ || x1 < config_.width || y1 < config_.height;
  setup_state_.width = x1;
  setup_state_.height = y1;
  // Pixel i's samples lie in [i 256 + 128 - r, i 256 + 128 + r] (setup.cpp's box): the first
  // pixel's lowest and the last pixel's highest.
  const int32_t r = setup_state_.sample_reach;
  reach_x_lo_ = x0 * kSubpixelOne + kSubpixelHalf - r;
  reach_y_lo_ = y0 * kSubpixelOne + kSubpixelHalf - r;
  reach_x_hi_ = (x1 - 1) * kSubpixelOne + kSubpixelHalf + r;
  reach_y_hi_ = (y1 - 1) * kSubpixelOne + kSubpixelHalf + r;
  carry_y_lo_ = y1 * kSubpixelOne + kSubpixelHalf - r;
  polygon_count_ = 0;
  stats_ = FrameStats{};
}

void Rasterizer::rewind(const Mark& m) {
  bins_.rewind(m.chunks, m.setups);
  setup_count_ = m.setups;
  polygon_count_ = m.polygons;
  stats_ = m.stats;
}

}  // namespace spectrast::raster
