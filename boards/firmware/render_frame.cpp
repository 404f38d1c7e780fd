#include "boards/firmware/render_frame.h"

#include <bit>
#include <cstring>

#include "boards/firmware/pixel_pack.h"
#include "raster/rasterizer.h"
#include "raster/tile_renderer.h"

namespace spectrast::firmware {
namespace {

struct Shader {
  static constexpr raster::ShaderHooks kTileHooks{.shade_to = true};
  using Color = fx::Rgb24;
  Color clear_color() const { return {0, 0, 0}; }
  void shade_to(const raster::Fragment& f, Color* out) const {
    shade_at(f.prim, f.bary[0], f.bary[1], f.bary[2], out);
  }
  Color shade(const raster::Fragment& f) const {
    Color c;
    shade_to(f, &c);
    return c;
  }
  Color resolve(const Color* s, int n) const {  // integer mean, as the host renderer's fixed path
    int64_t r = 0, g = 0, b = 0;
    for (int i = 0; i < n; ++i) r += s[i].r, g += s[i].g, b += s[i].b;
    return {int32_t(r / n), int32_t(g / n), int32_t(b / n)};
  }
};

struct Target {
  static constexpr raster::TargetHooks kTileHooks{
      .store_row = true, .store_fill = true, .shade_direct = true};
  const FrameTarget& to;
  const bool rgb565 = to.layout == platform::kLayoutRgb565;  // decided once, not per pixel
  void store(int32_t x, int32_t y, const fx::Rgb24& c) {
    const int bytes = to.layout.bytes_per_pixel();
    platform::store_pixel(to.layout, pack_layout(to.layout, c, x, y),
                          to.pixels + y * to.stride + x * bytes);
  }
  // Rows in RGB565, the MCU panels' layout, pack from the pre-quantised tables (pixel_pack.h):
  // the same bits as store(), without its divisions.
  void store_row(int32_t x, int32_t y, const fx::Rgb24* c, int32_t n) {
    if (!rgb565) {
      for (int32_t i = 0; i < n; ++i) store(x + i, y, c[i]);
      return;
    }
    uint8_t* out = to.pixels + y * to.stride + x * 2;
    for (int32_t i = 0; i < n; ++i, out += 2) {
      // The dither repeats every four pixels of a row, so a pixel the colour of the one four to
      // its left packs as that one did: runs of one colour (the background, flat areas) pack a
      // pixel in a comparison instead of three table lookups.
      if (i >= 4 && c[i].r == c[i - 4].r && c[i].g == c[i - 4].g && c[i].b == c[i - 4].b) {
        std::memcpy(out, out - 8, 2);
        continue;
      }
      store_rgb565(pack_rgb565(c[i], x + i, y), out);
    }
  }
  // One-sample RGB565 frames take fragments straight from the tile job: shade_rgb565 shades and
  // packs each into its pixel (the same bits as store_row of its colour), with no tile colour
  // buffer to clear and resolve.
  bool shades_direct() const { return rgb565; }
  void shade_direct(const Shader&, const raster::Fragment& f) {
    shade_rgb565(f.prim, f.bary[0], f.bary[1], f.bary[2], rgb565_round_up(f.x, f.y),
                 pixels + f.y * stride + f.x * 2);
  }
  uint8_t* const pixels = to.pixels;  // copies, one load each per fragment instead of two
  const int32_t stride = to.stride;
  // A rectangle of one colour (tiles no triangle touches): in RGB565 the dither repeats every
  // four pixels across and down, so each of the four rows of the pattern is packed once and
  // written four pixels per 64-bit store, the same bits as store_row.
  void store_fill(const raster::TileArea& a, const fx::Rgb24& c) {
    if (!rgb565) {
      for (int32_t y = a.y0; y < a.y1; ++y)
        for (int32_t x = a.x0; x < a.x1; ++x) store(x, y, c);
      return;
    }
    uint16_t pattern[4][4];  // [y & 3][i]: the pixel at x = a.x0 + i (+ 4 k)
    for (int32_t j = 0; j < 4; ++j)
      for (int32_t i = 0; i < 4; ++i) pattern[j][i] = pack_rgb565(c, a.x0 + i, j);
    for (int32_t y = a.y0; y < a.y1; ++y) {
      const uint16_t* row = pattern[y & 3];
      uint8_t* out = to.pixels + y * to.stride + a.x0 * 2;
      int32_t x = a.x0;
      for (; x + 4 <= a.x1; x += 4, out += 8) write_pixels(out, row, 4);
      write_pixels(out, row, a.x1 - x);
    }
  }
  static void write_pixels(uint8_t* out, const uint16_t* p, int32_t n) {
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out, p, size_t(n) * 2);
    } else {
      for (int32_t i = 0; i < n; ++i) store_rgb565(p[i], out + 2 * i);
    }
  }
};

raster::RasterConfig config() {
  raster::RasterConfig c;
  c.width = kScene.width;
  c.height = kScene.height;
  c.samples = kScene.samples;
  c.cull = raster::CullMode::kBack;
  c.max_vertices_per_submit = kScene.vertex_count;
  c.max_triangles = kScene.max_triangles;
  c.max_clipped = kScene.max_clipped;
  c.bin_chunks = kScene.bin_chunks;
  return c;
}

// g_arena is sized at build time by the generator; init() refuses one that is too small, so a
// mismatch is a reported error, never an overrun. The tile buffers are sized for the scene's
// samples (SPECTRAST_FIRMWARE_SAMPLES, from the scene file) at this build's tile size; ready()
// refuses a scene that needs more.
#ifndef SPECTRAST_FIRMWARE_SAMPLES
#define SPECTRAST_FIRMWARE_SAMPLES 4
#endif
alignas(8) uint8_t g_workspace[raster::tile_workspace_bytes<fx::Rgb24>(
    SPECTRAST_FIRMWARE_SAMPLES, raster::RasterConfig{}.depth_format)];

raster::Rasterizer g_rasterizer;

// The scene's limits never change: the rasterizer is set up on the first frame only.
bool ready() {
  static enum { kUnknown, kReady, kRefused } state = kUnknown;
  if (state == kUnknown) {
    const raster::RasterConfig c = config();
    const bool fits = g_rasterizer.init(c, g_arena, kArenaBytes) == raster::ConfigError::kOk &&
                      raster::tile_workspace_bytes<fx::Rgb24>(c) <= sizeof g_workspace;
    state = fits ? kReady : kRefused;
  }
  return state == kReady;
}

}  // namespace

FrameResult render_frame(const FrameTarget& to, FrameHash hash) {
  raster::Rasterizer& r = g_rasterizer;
  FrameResult result{false, 0, {}};
  if (!ready()) return result;
  r.begin_frame();
  const raster::ClusterView view = raster::cluster_view(kClipFromWorld, r.config());
  r.submit_clip_clusters(kClip, kScene.vertex_count, kIndices, kScene.triangle_count, kClusters,
                         kClusterTriangles, view);
  Target target{to};
  const Shader shader;
  for (uint32_t t = 0; t < r.tile_count(); ++t)
    raster::render_tile(r, t, g_workspace, shader, target);
  result.stats = r.stats();
  result.ok = result.stats.complete();
  if (hash == FrameHash::kCompute) result.hash = frame_hash(to);
  return result;
}

// The frame's rows without their stride padding.
uint64_t frame_hash(const FrameTarget& t) {
  uint64_t h = kFnvOffset;
  const uint32_t row = uint32_t(kScene.width * t.layout.bytes_per_pixel());
  for (int32_t y = 0; y < kScene.height; ++y) h = fnv1a(h, t.pixels + y * t.stride, row);
  return h;
}

FrameResult render_frame(uint16_t* fb, FrameHash hash) {
  return render_frame(
      FrameTarget{reinterpret_cast<uint8_t*>(fb), kScene.width * 2, platform::kLayoutRgb565}, hash);
}

}  // namespace spectrast::firmware
