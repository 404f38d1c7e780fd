#include "runtime/renderer.h"

#include "raster/arena.h"
#include "runtime/draw_order.h"
#include "runtime/instance_state.h"
#include "runtime/strip_draw.h"

namespace spectrast::runtime {

struct Renderer::Layout {
  void* raster_arena;
  size_t raster_bytes;
  void* depth;  // a strip's: the plane's Depth values, float or Q4.28, 4 bytes each
  InstanceState* instances;
  fx::BakedPair* pairs;  // light_count per instance
  int16_t (*meshlet_boxes)[4];
  uint32_t* meshlet_first;
  DrawEntry* draw_entries;
  uint32_t* draw_order;
  raster::ClipVertex* clip;
  raster::SnappedVertex* snapped;
  CarriedMeshlet* carried;  // carry_meshlets each
  uint8_t* carry_free;
  uint8_t* carry_slot_of;  // max_meshlets
  uint8_t* strips[2];
  uint32_t* strip_hashes;
  BakedPairRecord* rebaked;
  uint8_t* spectrum_replaced;
};

// Where a frame's pixels go during a pass: a strip buffer or the framebuffer.
struct Renderer::Output {
  uint8_t* pixels;
  int32_t stride, y0;
};

namespace {

raster::RasterConfig raster_config(const RuntimeConfig& c) {
  raster::RasterConfig r;
  r.width = c.width;
  r.height = c.height;
  r.samples = 1;
  r.cull = raster::CullMode::kBack;
  r.max_vertices_per_submit = kMeshletVertices;
  r.immediate = true;  // each triangle drawn into the strip as it comes (strip_draw.h)
  r.max_triangles = 0;
  r.bin_chunks = 0;
  r.max_clipped = 1;  // one clipped triangle's polygon at a time
  return r;
}

uint32_t strip_rows_px(const RuntimeConfig& c) {
  return uint32_t(c.strip_rows);
}

bool config_ok(const RuntimeConfig& c) {
  return c.width >= 1 && c.height >= 1 && c.width <= raster::kMaxViewportPx &&
         c.height <= raster::kMaxViewportPx && c.strip_rows >= 1 &&
         c.strip_rows <= raster::kMaxViewportPx && c.max_instances >= 1 && c.max_instances <= 256 &&
         c.max_meshlets >= 1 && c.carry_meshlets < StripCarry::kMaxSlots &&
         (c.vertex_stage == VertexStage::kFloat || c.vertex_stage == VertexStage::kFixed);
}

// The strip's bytes as native 32-bit words, FNV-1a style, then the tail: a change detector
// compared only with the same device's previous frame (so byte order does not matter), a
// quarter of byte-wise FNV's multiplies.
uint32_t strip_hash(const uint8_t* p, int32_t stride, int32_t row_bytes, int32_t rows) {
  uint32_t h = kFnv32Offset;
  for (int32_t y = 0; y < rows; ++y, p += stride) {
    int32_t i = 0;
    for (; i + 4 <= row_bytes; i += 4) {
      uint32_t w;
      __builtin_memcpy(&w, p + i, 4);
      h = (h ^ w) * 16777619u;
    }
    for (; i < row_bytes; ++i) h = (h ^ p[i]) * 16777619u;
  }
  return h;
}

// n depths of the plane's type set to 1 (the far plane), eight at a time as one block copy
// where it can: a Cortex-M stores the block with one store-multiple instead of eight stores and
// their loop.
template <class Plane>
void clear_depth(void* buffer, size_t n) {
  using Depth = typename Plane::Depth;
  Depth* depth = static_cast<Depth*>(buffer);
  Depth far[8];
  for (Depth& f : far) f = Plane::kFar;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) __builtin_memcpy(depth + i, far, sizeof far);
  for (; i < n; ++i) depth[i] = Plane::kFar;
}

}  // namespace

const char* to_string(InitError e) {
  switch (e) {
    case InitError::kOk:
      return "ok";
    case InitError::kPackNotOpen:
      return "the asset pack is not open";
    case InitError::kConfig:
      return "a size or capacity of RuntimeConfig is out of range";
    case InitError::kRaster:
      return "the rasterizer refused its configuration";
    case InitError::kMemoryTooSmall:
      return "memory is smaller than Renderer::memory_bytes()";
    case InitError::kNoSpectra:
      return "light_spectra needs a pack with its spectra (pack_assets --spectra)";
  }
  return "unknown";
}

const char* to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kIncomplete:
      return "incomplete: triangles were dropped (stats.dropped_capacity)";
    case FrameStatus::kBadInput:
      return "bad frame input (mesh, material, light count, matrix or range)";
    case FrameStatus::kDisplayTimeout:
      return "the display did not take a strip in time";
    case FrameStatus::kNotInitialised:
      return "the renderer is not initialised";
    case FrameStatus::kWrongOutput:
      return "render() for the other output mode";
  }
  return "unknown";
}

// The layout of `memory`, from its start; base == nullptr only measures. The bytes used, or 0
// when the config or pack is unusable or the memory too small.
size_t Renderer::lay_out(const RuntimeConfig& c, const AssetPack& pack, uint8_t* base, size_t size,
                         Layout* out) {
  if (!config_ok(c) || !pack.is_open()) return 0;
  const raster::RasterConfig rc = raster_config(c);
  const size_t raster_bytes = raster::Rasterizer::arena_bytes(rc);
  if (raster_bytes == 0) return 0;
  raster::Arena arena(base, size);
  out->raster_bytes = raster_bytes;
  out->raster_arena = arena.take<uint64_t>((raster_bytes + 7) / 8);
  out->depth = arena.take<int32_t>(size_t(c.width) * strip_rows_px(c));
  out->instances = arena.take<InstanceState>(c.max_instances);
  out->pairs = arena.take<fx::BakedPair>(size_t{c.max_instances} * pack.light_count());
  out->meshlet_boxes = reinterpret_cast<int16_t(*)[4]>(arena.take<uint64_t>(c.max_meshlets));
  out->meshlet_first = arena.take<uint32_t>(c.max_instances);
  out->draw_entries = arena.take<DrawEntry>(c.max_meshlets);
  out->draw_order = arena.take<uint32_t>(c.max_meshlets);
  out->clip = arena.take<raster::ClipVertex>(kMeshletVertices);
  out->snapped = arena.take<raster::SnappedVertex>(kMeshletVertices);
  out->carried = arena.take<CarriedMeshlet>(c.carry_meshlets);
  out->carry_free = arena.take<uint8_t>(c.carry_meshlets);
  out->carry_slot_of = arena.take<uint8_t>(c.max_meshlets);
  const size_t strip_bytes = size_t(c.width) * bytes_per_pixel(c.format) * strip_rows_px(c);
  for (uint8_t*& s : out->strips)
    s = c.output == OutputMode::kStrips ? arena.take<uint8_t>(strip_bytes) : nullptr;
  out->strip_hashes = arena.take<uint32_t>(strip_count(c));
  out->rebaked = nullptr;
  out->spectrum_replaced = nullptr;
  if (c.light_spectra) {
    out->rebaked = arena.take<BakedPairRecord>(size_t{pack.light_count()} * pack.material_count());
    out->spectrum_replaced = arena.take<uint8_t>(pack.light_count());
  }
  if (base != nullptr && arena.failed()) return 0;
  return arena.used();
}

size_t Renderer::memory_bytes(const RuntimeConfig& config, const AssetPack& pack) {
  Layout layout;
  return lay_out(config, pack, nullptr, 0, &layout);
}

InitError Renderer::init(const RuntimeConfig& config, const AssetPack& pack, void* memory,
                         size_t size) {
  pack_ = nullptr;
  if (!pack.is_open()) return InitError::kPackNotOpen;
  if (!config_ok(config)) return InitError::kConfig;
  if (config.light_spectra && !pack.has_spectra()) return InitError::kNoSpectra;
  const size_t needed = memory_bytes(config, pack);
  if (needed == 0) return InitError::kRaster;
  // Measured from address 0, so the base must be 8-aligned for the same layout.
  if (memory == nullptr || size < needed || reinterpret_cast<uintptr_t>(memory) % 8 != 0)
    return InitError::kMemoryTooSmall;
  Layout l;
  if (lay_out(config, pack, static_cast<uint8_t*>(memory), size, &l) == 0)
    return InitError::kMemoryTooSmall;
  if (raster_.init(raster_config(config), l.raster_arena, l.raster_bytes) !=
      raster::ConfigError::kOk) {
    return InitError::kRaster;
  }
  config_ = config;
  depth_ = l.depth;
  instances_ = l.instances;
  for (uint32_t i = 0; i < config.max_instances; ++i)
    instances_[i].material.pair = l.pairs + size_t{i} * pack.light_count();
  meshlet_boxes_ = l.meshlet_boxes;
  meshlet_first_ = l.meshlet_first;
  draw_entries_ = l.draw_entries;
  draw_order_ = l.draw_order;
  draw_count_ = 0;
  clip_ = l.clip;
  snapped_ = l.snapped;
  carry_.bind(l.carried, l.carry_free, l.carry_slot_of, config.carry_meshlets);
  strips_[0] = l.strips[0];
  strips_[1] = l.strips[1];
  strip_hashes_ = l.strip_hashes;
  rebaked_ = l.rebaked;
  spectrum_replaced_ = l.spectrum_replaced;
  for (uint32_t i = 0; rebaked_ != nullptr && i < pack.light_count(); ++i)
    spectrum_replaced_[i] = 0;
  strip_count_ = strip_count(config);
  sent_[0] = sent_[1] = false;
  have_previous_ = false;
  pack_ = &pack;
  return InitError::kOk;
}

uint32_t Renderer::strip_count(const RuntimeConfig& c) {
  return (uint32_t(c.height) + strip_rows_px(c) - 1) / strip_rows_px(c);
}

int32_t Renderer::strip_top(uint32_t strip) const {
  return int32_t(strip * strip_rows_px(config_));
}
int32_t Renderer::strip_height(uint32_t strip) const {
  const int32_t left = config_.height - strip_top(strip), rows = int32_t(strip_rows_px(config_));
  return left < rows ? left : rows;
}

// Calls visit(Visit) for the frame's meshlets that can reach the window's pixels, in the frame's
// draw order (draw_order.h: the same in every pass).
template <class Visitor>
void Renderer::for_each_meshlet(const raster::PixelWindow& window, Visitor&& visit) const {
  const int32_t x0 = window.x0, x1 = window.x1, y0 = window.y0, y1 = window.y1;
  const bool last = y1 >= config_.height;
  for (uint32_t d = 0; d < draw_count_; ++d) {
    const uint32_t i = draw_order_[d] >> 24, k = draw_order_[d] & kDrawMeshletMask;
    const int16_t* box = meshlet_boxes_[meshlet_first_[i] + k];  // x0, x1, y0, y1
    if (box[1] < x0 || box[0] >= x1 || box[3] < y0 || box[2] >= y1) continue;
    const bool inside = box[0] >= x0 && box[1] < x1 && box[2] >= y0 && box[3] < y1;
    visit(Visit{
        d, i, k,
        inside ? raster::Rasterizer::Reach::kInsideWindow : raster::Rasterizer::Reach::kUnknown,
        !last && box[3] >= y1, (draw_order_[d] & kLobeFree) != 0});
  }
}

// One strip: cleared, then the meshlets that can reach it, in order, each triangle drawn into
// the strip's pixels and depth as the rasterizer hands it over (strip_draw.h).
template <PixelFormat kFormat, class Plane>
void Renderer::draw_strip_in(uint32_t strip, const Output& out, FrameResult& result) {
  const int32_t y0 = strip_top(strip), y1 = y0 + strip_height(strip);
  StripCanvas canvas{&pack_->display(),
                     out.pixels,
                     out.stride,
                     out.y0,
                     raster::DepthWindow{depth_, 0, y0, config_.width, y1, config_.width},
                     nullptr,
                     nullptr,
                     {},
                     {},
                     nullptr,
                     nullptr};
  canvas.shaded = raster::TriangleSink{&canvas, &draw_to_canvas<kFormat, Plane>};
  canvas.black = raster::TriangleSink{&canvas, &draw_black_to_canvas<kFormat, Plane>};
  fill_rows<kFormat>(canvas, config_.width, y0, y1, fx::Rgb24{0, 0, 0});
  clear_depth<Plane>(depth_, size_t(config_.width) * size_t(y1 - y0));
  const raster::PixelWindow window{0, y0, config_.width, y1};
  raster_.begin_immediate(window, canvas.shaded);
  for_each_meshlet(window, [&](const Visit& visit) {
    submit_meshlet(canvas, visit);
    ++result.meshlets_drawn;
  });
  ++result.passes;
  result.stats += raster_.stats();
  if (!raster_.stats().complete()) result.status = FrameStatus::kIncomplete;
}

// The pixel format and the plane arithmetic (the vertex stage's: raster/immediate_triangle.h)
// chosen once a strip, not per pixel.
template <class Plane>
void Renderer::draw_strip_with(uint32_t strip, const Output& out, FrameResult& result) {
  switch (config_.format) {
    case PixelFormat::kRgb565:
      return draw_strip_in<PixelFormat::kRgb565, Plane>(strip, out, result);
    case PixelFormat::kRgb565Swapped:
      return draw_strip_in<PixelFormat::kRgb565Swapped, Plane>(strip, out, result);
    case PixelFormat::kRgb888:
      return draw_strip_in<PixelFormat::kRgb888, Plane>(strip, out, result);
    case PixelFormat::kXrgb8888:
      return draw_strip_in<PixelFormat::kXrgb8888, Plane>(strip, out, result);
  }
}
void Renderer::draw_strip(uint32_t strip, const Output& out, FrameResult& result) {
  if (config_.vertex_stage == VertexStage::kFixed) {
    draw_strip_with<raster::ImmediatePlane>(strip, out, result);
  } else {
    draw_strip_with<raster::FloatPlane>(strip, out, result);
  }
}

// A strip's change against the previous frame, recorded for the next.
bool Renderer::strip_changed(uint32_t strip, const uint8_t* pixels, int32_t stride, int32_t rows) {
  const uint32_t h =
      strip_hash(pixels, stride, config_.width * bytes_per_pixel(config_.format), rows);
  const bool changed = !have_previous_ || strip_hashes_[strip] != h;
  strip_hashes_[strip] = h;
  return changed;
}

FrameResult Renderer::begin(const FrameInput& input, OutputMode mode) {
  FrameResult result;
  if (pack_ == nullptr) return result;
  if (config_.output != mode) {
    result.status = FrameStatus::kWrongOutput;
    return result;
  }
  result.status = prepare(input, result);
  carry_.reset(draw_count_);
  return result;
}

void Renderer::note_change(FrameResult& result, uint32_t strip, bool changed) {
  if (changed) result.changed_bands |= uint64_t{1} << (strip < 63 ? strip : 63);
}

FrameResult Renderer::render(const FrameInput& input, const BandSink& sink) {
  FrameResult result = begin(input, OutputMode::kStrips);
  if (result.status != FrameStatus::kOk) return result;
  const int32_t stride = config_.width * bytes_per_pixel(config_.format);
  for (uint32_t b = 0; b < strip_count_; ++b) {
    const uint32_t slot = b & 1;
    if (sent_[slot] && sink.wait != nullptr && !sink.wait(sink.user, slot)) {
      result.status = FrameStatus::kDisplayTimeout;
      return result;
    }
    sent_[slot] = false;
    const int32_t y0 = strip_top(b), rows = strip_height(b);
    Output out{strips_[slot], stride, y0};
    draw_strip(b, out, result);
    const bool changed = strip_changed(b, strips_[slot], stride, rows);
    note_change(result, b, changed);
    const Band band{b, slot, 0, y0, config_.width, rows, strips_[slot], stride, changed};
    if (sink.send != nullptr) sink.send(sink.user, band);
    sent_[slot] = true;
  }
  have_previous_ = true;
  return result;
}

FrameResult Renderer::render(const FrameInput& input, uint8_t* framebuffer, int32_t stride) {
  FrameResult result = begin(input, OutputMode::kFrame);
  if (result.status != FrameStatus::kOk) return result;
  Output out{framebuffer, stride, 0};
  for (uint32_t b = 0; b < strip_count_; ++b) {  // strips too: the depth is a strip's
    draw_strip(b, out, result);
    note_change(result, b,
                strip_changed(b, framebuffer + strip_top(b) * stride, stride, strip_height(b)));
  }
  have_previous_ = true;
  return result;
}

}  // namespace spectrast::runtime
