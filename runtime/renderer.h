// The firmware component: renders frames of an asset pack from a FrameInput, with everything in
// one caller-owned buffer (Renderer::memory_bytes), no heap, no globals (any number of renderers
// in one image), no OS. A frame goes to a whole framebuffer, or out in strips of tile rows to a
// BandSink while the next strip renders (two strip buffers: a DMA-driven panel sends one while
// the other fills, as LVGL's and Arm-2D's partial framebuffers do).
//
//   Renderer r;
//   r.init(config, pack, memory, Renderer::memory_bytes(config, pack));   // once
//   r.render(input, sink);                    // each frame, strips (OutputMode::kStrips)
//   r.render(input, framebuffer, stride);     // or the whole frame (OutputMode::kFrame)
//
// Both outputs are drawn strip by strip. For a strip, each visible meshlet (at most 64 vertices)
// whose back-face cone does not cull it and whose screen box reaches the strip is transformed
// (VertexStage: float, or integers without an FPU) and each of its triangles that reaches the
// strip is drawn at once (raster::Rasterizer::begin_immediate), every covered pixel depth-tested
// against the strip's own depth buffer and shaded in the fixed-point microcontroller tier
// (spectral/fixed/mcu_kernels.h) in object space straight into the strip's pixels. Nothing is
// kept between triangles, so a strip holds any number of them in the same memory: one geometry
// pass a strip, never a triangle dropped for room.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/rasterizer.h"
#include "runtime/asset_pack.h"
#include "runtime/frame_input.h"
#include "runtime/spectrum_bake.h"
#include "runtime/strip_carry.h"
#include "spectral/fixed/mcu_kernels.h"

namespace spectrast::runtime {

enum class PixelFormat : uint8_t {
  kRgb565,         // little-endian 16-bit words, 4x4 ordered dither
  kRgb565Swapped,  // the same, high byte first (as SPI panels take it)
  kRgb888,         // R, G, B bytes
  kXrgb8888,       // little-endian 32-bit words 0x00RRGGBB
};
constexpr int32_t bytes_per_pixel(PixelFormat f) {
  return f == PixelFormat::kXrgb8888 ? 4 : (f == PixelFormat::kRgb888 ? 3 : 2);
}

enum class OutputMode : uint8_t { kFrame, kStrips };

// Positions to snapped window vertices, and each covered pixel's depth and weights: float where
// the core has an FPU, integers where it has none (runtime/float_vertex.h, runtime/fixed_vertex.h,
// raster/immediate_triangle.h's FloatPlane and ImmediatePlane; a meshlet that needs clipping
// takes the rasterizer's clipping path, in double). Each stage gives the same bits on every
// target; the two differ from each other in samples within about a subpixel of an edge, and by
// a few 2^-26 in the weights a pixel is shaded at.
enum class VertexStage : uint8_t { kFloat, kFixed };
#if defined(__arm__) && !defined(__ARM_FP)
inline constexpr VertexStage kNativeVertexStage = VertexStage::kFixed;
#else
inline constexpr VertexStage kNativeVertexStage = VertexStage::kFloat;
#endif

struct RuntimeConfig {
  int32_t width = 320, height = 240;
  PixelFormat format = PixelFormat::kRgb565;
  OutputMode output = OutputMode::kStrips;
  int32_t strip_rows = 64;  // pixel rows a strip (and a change-report band) holds, 1 .. 4096
  VertexStage vertex_stage = kNativeVertexStage;
  uint32_t max_instances = 4;    // instances one frame draws
  uint32_t max_meshlets = 1024;  // meshlets of one frame's instances, summed
  // Meshlets whose snapped vertices a strip keeps for the strip below (strip_carry.h), 0 .. 254,
  // 1,040 bytes each: fewer only snap and test more again, the pictures are the same.
  uint32_t carry_meshlets = 48;
  // Meshlets whose specular lobe is 0 at every pixel (lobe_bound.h, decided a frame) shaded by
  // the kernel without it: the same pictures, fewer instructions. Off only to measure it.
  bool lobe_free_meshlets = true;
  // Memory for every material's baked pair of every light (1,560 bytes each), so that
  // Renderer::set_light_spectrum can replace a light's spectrum; the pack must hold its spectra.
  bool light_spectra = false;
};

// A finished strip: rows [y, y + height) of the frame, all `width` pixels, `stride` bytes apart.
struct Band {
  uint32_t index;  // strip number from the top
  uint32_t slot;   // which of the two strip buffers holds it (0 or 1)
  int32_t x, y, width, height;
  const uint8_t* pixels;
  int32_t stride;
  bool changed;  // its pixels differ from the same strip of the previous frame
};

struct BandSink {
  void* user = nullptr;
  // Takes a strip (starts its DMA, say) and returns; the renderer writes to that slot again only
  // after wait(slot) has returned true.
  void (*send)(void* user, const Band& band) = nullptr;
  // Until the strip last sent from `slot` has left its buffer; false when the display did not
  // finish in the application's time limit (the frame stops: FrameStatus::kDisplayTimeout).
  // Null: send() is synchronous.
  bool (*wait)(void* user, uint32_t slot) = nullptr;
};

enum class InitError : uint8_t {
  kOk,
  kPackNotOpen,
  kConfig,  // a size or capacity of RuntimeConfig out of range (config_error says which)
  kRaster,  // the rasterizer refused its config
  kMemoryTooSmall,
  kNoSpectra,  // light_spectra, and the pack holds no spectra (pack_assets --spectra)
};
const char* to_string(InitError error);

enum class FrameStatus : uint8_t {
  kOk,
  kIncomplete,      // a triangle was dropped (stats.dropped_capacity): not by this design's
                    // sizes, which draw every triangle at once, but checked all the same
  kBadInput,        // an instance's mesh or material, a light count, a matrix out of range
  kDisplayTimeout,  // BandSink::wait gave up
  kNotInitialised,
  kWrongOutput,  // render() for the other OutputMode
};
const char* to_string(FrameStatus status);

struct FrameResult {
  FrameStatus status = FrameStatus::kNotInitialised;
  uint32_t passes = 0;              // geometry passes: one a strip
  uint32_t meshlets_drawn = 0;      // meshlet submissions (once per strip it reaches)
  uint32_t meshlets_culled = 0;     // skipped whole by their back-face cone, once per frame
  uint32_t meshlets_lobe_free = 0;  // of the rest, shaded without their lobe (lobe_bound.h)
  raster::FrameStats stats;         // summed over the passes
  uint64_t changed_bands = 0;       // bit i: strip i changed (strips past 63 share bit 63)
};

struct StripCanvas;  // strip_draw.h
struct DrawEntry;    // draw_order.h

// In the tile size's namespace like raster::Rasterizer, which it holds (raster/limits.h): a
// program compiled with another tile size than the library's fails to link.
inline namespace SPECTRAST_TILE_NAMESPACE {

class Renderer {
 public:
  // Exact bytes init() needs for `config` with `pack`; 0 when either is unusable.
  static size_t memory_bytes(const RuntimeConfig& config, const AssetPack& pack);
  InitError init(const RuntimeConfig& config, const AssetPack& pack, void* memory, size_t size);

  FrameResult render(const FrameInput& input, const BandSink& sink);
  FrameResult render(const FrameInput& input, uint8_t* framebuffer, int32_t stride);

  // Replaces light `light`'s spectrum from the next frame on: every material baked again against
  // `values` (bake_light_spectrum: one per pack.spectral_samples(), scaled to the light's packed
  // luminance) into this renderer's memory. On an error the light takes the pack's own spectrum
  // again, so no frame is drawn from a partial bake.
  BakeError set_light_spectrum(uint32_t light, const float* values, uint32_t count);
  void restore_light_spectrum(uint32_t light);  // the pack's spectrum again
  // The coefficients frames take for (material, light): the re-baked ones or the pack's.
  const BakedPairRecord& light_pair(uint32_t material, uint32_t light) const;

  const RuntimeConfig& config() const { return config_; }
  uint32_t strip_count() const { return strip_count_; }

  struct InstanceState;  // per frame (renderer.cpp)
  struct Output;

 private:
  struct Layout;
  static size_t lay_out(const RuntimeConfig& config, const AssetPack& pack, uint8_t* base,
                        size_t size, Layout* out);
  static uint32_t strip_count(const RuntimeConfig& config);
  FrameResult begin(const FrameInput& input, OutputMode mode);
  FrameStatus prepare(const FrameInput& input, FrameResult& result);
  // A meshlet as a strip visits it: draw entry d, meshlet k of instance i, and how its pixels
  // lie against the strip's window.
  struct Visit {
    uint32_t d, i, k;
    raster::Rasterizer::Reach reach;  // kInsideWindow: every pixel it can reach is in the window
    bool continues;                   // it can reach the strip below too
    bool lobe_free;                   // its lobe is 0 at every pixel (lobe_bound.h)
  };
  template <class Visitor>
  void for_each_meshlet(const raster::PixelWindow& window, Visitor&& visit) const;
  void submit_meshlet(StripCanvas& canvas, const Visit& visit);
  static bool snap_fixed(const InstanceState& s, const MeshletRecord& ml,
                         raster::SnappedVertex* out);
  static bool snap_float(const InstanceState& s, const MeshletRecord& ml,
                         raster::SnappedVertex* out);
  void submit_clipped(const InstanceState& s, const MeshletRecord& ml, uint32_t prim);
  void draw_strip(uint32_t strip, const Output& out, FrameResult& result);
  template <PixelFormat kFormat, class Plane>
  void draw_strip_in(uint32_t strip, const Output& out, FrameResult& result);
  template <class Plane>
  void draw_strip_with(uint32_t strip, const Output& out, FrameResult& result);
  int32_t strip_top(uint32_t strip) const;     // first frame row
  int32_t strip_height(uint32_t strip) const;  // rows (the last strip may be shorter)
  bool strip_changed(uint32_t strip, const uint8_t* pixels, int32_t stride, int32_t rows);
  static void note_change(FrameResult& result, uint32_t strip, bool changed);

  RuntimeConfig config_{};
  const AssetPack* pack_ = nullptr;
  raster::Rasterizer raster_;
  void* depth_ = nullptr;  // a strip's, width x strip_rows: the plane's Depth values (4 bytes)
  InstanceState* instances_ = nullptr;  // config_.max_instances
  uint32_t instance_count_ = 0;
  // config_.max_meshlets: the pixels a meshlet can reach (x0, x1, y0, y1) when not culled
  int16_t (*meshlet_boxes_)[4] = nullptr;
  uint32_t* meshlet_first_ = nullptr;  // per instance: its first entry in meshlet_boxes_
  // config_.max_meshlets: the frame's meshlets that are not culled, in submission order with
  // their keys, then as instance << 24 | meshlet in the frame's draw order (draw_order.h)
  DrawEntry* draw_entries_ = nullptr;
  uint32_t* draw_order_ = nullptr;
  uint32_t draw_count_ = 0;
  raster::ClipVertex* clip_ = nullptr;        // kMeshletVertices
  raster::SnappedVertex* snapped_ = nullptr;  // kMeshletVertices
  StripCarry carry_;                          // config_.carry_meshlets slots
  uint8_t* strips_[2] = {nullptr, nullptr};
  uint32_t* strip_hashes_ = nullptr;  // per strip, the previous frame's
  // light_spectra: per light, its material_count re-baked pairs and whether frames take them
  BakedPairRecord* rebaked_ = nullptr;
  uint8_t* spectrum_replaced_ = nullptr;
  uint32_t strip_count_ = 0;
  bool sent_[2] = {false, false};  // a strip buffer handed to the sink and not waited for
  bool have_previous_ = false;
};

}  // namespace SPECTRAST_TILE_NAMESPACE
}  // namespace spectrast::runtime
