// The frame front end: vertices in (clip or window space), triangles out to tile bins.
//
//   init(config, arena)  once: lays out every buffer in caller-owned memory
//   begin_frame()        per frame: empties the bins, zeroes the counters
//   begin_frame(window)  the same for a window of whole tiles: only its pixels are set up and
//                        binned (strips, and a frame whose geometry needs several passes)
//   begin_immediate()    instead, with RasterConfig::immediate: a window of pixels whose
//                        triangles go to a TriangleSink as they come, nothing kept
//   submit_clip()        per draw: clip-space triangles (cull, clip, snap, set up, bin)
//   submit_window()      per draw: window-space triangles, same path without the projection
//   render_tile()        per tile, from any thread (tile_renderer.h); tiles are independent
//
// Nothing here allocates; a full arena drops triangles and counts them in FrameStats.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/bins.h"
#include "raster/clip.h"
#include "raster/cluster_cull.h"
#include "raster/config.h"
#include "raster/setup.h"
#include "raster/stats.h"
#include "raster/vertex.h"

namespace spectrast::raster {

// Barycentrics of a clipped polygon's points in the triangle it was clipped from.
struct ClipPolygon {
  float bary[kMaxClipPoints][3];
};

// A rectangle of whole tiles of the frame, in tiles: x0, y0 its first column and row.
struct TileWindow {
  uint32_t x0, y0, columns, rows;
};

// Pixels [x0, x1) x [y0, y1) of the frame.
struct PixelWindow {
  int32_t x0, y0, x1, y1;
};

// Where an immediate rasterizer's triangles go (RasterConfig::immediate): each one that passes
// the cull, clip and window tests, in submission order, its vertices snapped and area2 their
// signed_area2 (not 0). A piece of a clipped triangle comes with its polygon and the three of its
// points it spans (their barycentrics in the submitted triangle), else poly is null. draw()
// returns kOk when it drew the triangle (raster/immediate_triangle.h draws one), kOutside when no
// pixel centre of the window lies in its box.
struct TriangleSink {
  void* user = nullptr;
  SetupResult (*draw)(void* user, const SnappedVertex v[3], int64_t area2, uint32_t prim,
                      const ClipPolygon* poly, const uint8_t fan[3]) = nullptr;
};

inline namespace SPECTRAST_TILE_NAMESPACE {  // limits.h: the tile size in the link names

class Rasterizer {
 public:
  // Bytes of arena that init() needs for `config` (0 when the config is invalid).
  static size_t arena_bytes(const RasterConfig& config);
  static ConfigError validate(const RasterConfig& config);

  ConfigError init(const RasterConfig& config, void* arena, size_t arena_size);

  void begin_frame();
  // What has been set up so far, to go back to: a pass that runs out of room for a batch of
  // triangles rewinds to before it, draws what it has and takes the batch again (the firmware
  // component's strips), so nothing is drawn in part or counted twice.
  struct Mark {
    uint32_t setups, polygons, chunks;
    FrameStats stats;
  };
  Mark mark() const { return {setup_count_, polygon_count_, bins_.chunks_used(), stats_}; }
  // Forgets the triangles submitted since `m`: their setups, clip polygons, bin references and
  // counts. Only within the frame (or window) the mark was taken in.
  void rewind(const Mark& m);
  // False (and nothing changed) when the window is empty or reaches past the frame's tiles.
  // Tiles are then numbered within the window: tile t is column t % tiles_x(), row t / tiles_x()
  // counted from the window's corner (origin_x(), origin_y() in pixels). The clip planes, the
  // viewport transform and snapping stay the frame's, so a window's pixels are bit for bit the
  // ones the whole frame gives them.
  bool begin_frame(const TileWindow& window);
  // Starts an immediate window (RasterConfig::immediate): the submits that follow hand their
  // triangles to `sink` and keep nothing, with the frame's clip planes, viewport and snapping as
  // begin_frame's. False (nothing changed) when not immediate, the sink has no draw, or the window
  // is empty or reaches past the frame.
  bool begin_immediate(const PixelWindow& window, const TriangleSink& sink);
  // The immediate pass's sink for the triangles that follow (one with a draw: a null draw is
  // ignored), so a caller can draw a batch of its own another way.
  void set_sink(const TriangleSink& sink) {
    if (sink.draw != nullptr) sink_ = sink;
  }
  void submit_clip(const ClipVertex* vertices, uint32_t vertex_count, const uint32_t* indices,
                   uint32_t triangle_count, uint32_t prim_base);
  // The same with byte indices (a meshlet's, at most 256 vertices: the firmware component's
  // packed triangles, read in place).
  void submit_clip(const ClipVertex* vertices, uint32_t vertex_count, const uint8_t* indices,
                   uint32_t triangle_count, uint32_t prim_base);
  void submit_window(const WindowVertex* vertices, uint32_t vertex_count, const uint32_t* indices,
                     uint32_t triangle_count, uint32_t prim_base);
  // Triangles whose vertices a caller's own vertex stage has already put in window space and
  // snapped (the firmware component's fixed-point stage, runtime/fixed_vertex.h), each vertex
  // inside the guard band with w > 0 and 0 <= z <= 1, so none needs clipping: then culled,
  // degenerate and outside triangles are dropped and the rest set up and binned as submit_clip
  // does with such vertices.
  void submit_snapped(const SnappedVertex* vertices, uint32_t vertex_count, const uint32_t* indices,
                      uint32_t triangle_count, uint32_t prim_base);
  // `reach`: kInsideWindow when the caller knows every vertex lies within an immediate pass's
  // window (a bound of the meshlet's screen box), so the per-triangle window test is skipped; a
  // triangle outside it anyway draws nothing, as the sink's draw keeps to its window.
  enum class Reach : uint8_t { kUnknown, kInsideWindow };
  void submit_snapped(const SnappedVertex* vertices, uint32_t vertex_count, const uint8_t* indices,
                      uint32_t triangle_count, uint32_t prim_base, Reach reach = Reach::kUnknown);
  // The same in an immediate pass over one strip of a frame drawn in strips, for at most
  // kMaskTriangles triangles: only those whose bit is set in `take` (null: all), and each of
  // them whose vertices reach the rows below the window (the next strip: what outside_window
  // would not refuse there) has its bit set in `carry` (null: not wanted), all others cleared;
  // carry may be take. A strip below then takes just those, and no triangle another strip alone
  // can hold is tested twice.
  static constexpr uint32_t kMaskTriangles = 128;
  struct TriangleMask {
    uint32_t bits[kMaskTriangles / 32];
  };
  void submit_snapped_strip(const SnappedVertex* vertices, uint32_t vertex_count,
                            const uint8_t* indices, uint32_t triangle_count, uint32_t prim_base,
                            const TriangleMask* take, TriangleMask* carry);
  // submit_clip (prim_base 0) for a mesh in clusters of `cluster_triangles` consecutive triangles
  // (the last may be shorter), clusters[c] the bounds of cluster c: a cluster the rasterizer would
  // cull whole (cluster_cull.h, against `view`, the frame's) is skipped, and a vertex is projected
  // only when a drawn cluster's triangle uses it. The same frame and statistics as submit_clip
  // (which cluster_triangles = 0 falls back to).
  void submit_clip_clusters(const ClipVertex* vertices, uint32_t vertex_count,
                            const uint32_t* indices, uint32_t triangle_count,
                            const ClusterBounds* clusters, uint32_t cluster_triangles,
                            const ClusterView& view);

  const RasterConfig& config() const { return config_; }
  const FrameStats& stats() const { return stats_; }
  uint32_t tiles_x() const { return tiles_x_; }
  uint32_t tiles_y() const { return tiles_y_; }
  uint32_t tile_count() const { return tiles_x_ * tiles_y_; }
  // The bin of the window's tile `tile` (bins() holds the frame's tiles, row by row).
  uint32_t bin_index(uint32_t tile) const {
    return (window_y0_ + tile / tiles_x_) * frame_tiles_x_ + window_x0_ + tile % tiles_x_;
  }
  int32_t origin_x() const { return origin_x_; }  // the window's first pixel column
  int32_t origin_y() const { return origin_y_; }
  uint32_t frame_tiles_x() const { return frame_tiles_x_; }
  uint32_t frame_tiles_y() const { return frame_tiles_y_; }

  const BinPool& bins() const { return bins_; }
  const TriangleSetup& setup(uint32_t index) const { return setups_[index]; }
  const ClipPolygon& clip_polygon(int32_t index) const { return polygons_[index]; }

 private:
  // Per-vertex work done once per submit, shared by every triangle using the vertex.
  struct VertexState {
    SnappedVertex snapped;
    uint32_t outcode;
  };
  struct Viewport {  // window = scale * (clip / w) + offset
    double scale_x, offset_x, scale_y, offset_y;
  };

  template <class Vertex, class Index>
  void submit(const Vertex* vertices, uint32_t vertex_count, const Index* indices,
              uint32_t triangle_count, uint32_t prim_base, const Viewport& viewport);
  // What the triangle loops do with a triangle, decided once a submit so that no path pays for
  // another's tests: bin it for the whole frame (no window test: the outcodes' viewport sides
  // reject what lies wholly outside), bin it for a window (the early window test first), or hand
  // it to the sink (RasterConfig::immediate).
  enum class Pass : uint8_t { kFrame, kWindow, kImmediate };
  template <Pass kPass>
  struct PassTag {
    static constexpr Pass value = kPass;
  };
  // f(PassTag<P>{}) for this submit's pass P.
  template <class F>
  void with_pass(F&& f) {
    if (config_.immediate) {
      f(PassTag<Pass::kImmediate>{});
    } else if (windowed_) {
      f(PassTag<Pass::kWindow>{});
    } else {
      f(PassTag<Pass::kFrame>{});
    }
  }
  // Triangles [first, end): cull, clip, set up, bin. kLazy: vertex states are computed
  // on first use (submit_clip_clusters), else the caller computed them all.
  template <class Vertex, bool kLazy, class Index, Pass kPass>
  void submit_triangles(const Vertex* vertices, uint32_t vertex_count, const Index* indices,
                        uint32_t first, uint32_t end, uint32_t prim_base, const Viewport& viewport);
  template <class Index, Pass kPass, bool kInsideWindow = false>
  void submit_snapped_triangles(const SnappedVertex* vertices, uint32_t vertex_count,
                                const Index* indices, uint32_t triangle_count, uint32_t prim_base);
  // One triangle of submit_snapped_triangles (tri: its three indices); with kCarry, true when
  // it reaches the rows below the window (carry_y_lo_).
  template <class Index, Pass kPass, bool kInsideWindow, bool kCarry>
  [[gnu::always_inline]] bool submit_snapped_triangle(const SnappedVertex* vertices,
                                                      uint32_t vertex_count, const Index* tri,
                                                      uint32_t prim);
  template <class Vertex>
  [[gnu::always_inline]] void vertex_state(const Vertex& vertex, VertexState& state,
                                           const Viewport& viewport) const;
  Viewport clip_viewport()
      const;  // submit_clip's: window = (W / 2, -H / 2) (clip / w) + (W / 2, H / 2)
  // Counts the triangles submitted; false (and counted dropped) when the vertices do not fit,
  // else the clip planes are built for `viewport`.
  bool begin_submit(uint32_t vertex_count, uint32_t triangle_count, const Viewport& viewport);
  void build_planes(const Viewport& viewport);
  // The window's pixels [x0, x1) x [y0, y1): reach, origin and setup bounds; counters zeroed.
  void set_window(int32_t x0, int32_t y0, int32_t x1, int32_t y1);
  // outcode and snap run once per vertex: inlined into the vertex pass (measured,
  // docs/performance.md).
  [[gnu::always_inline]] uint32_t outcode(const double pos[4]) const;
  uint32_t plane_bits(const double pos[4], uint32_t first,
                      uint32_t end) const;  // planes [first, end)
  [[gnu::always_inline]] SnappedVertex snap(const double pos[4], const Viewport& viewport) const;
  void clip_and_add(const double pos[3][4], uint32_t plane_mask, uint32_t prim,
                    const Viewport& viewport);
  // kWindow's tests hold for every window, the whole frame too (clipped pieces take it).
  template <Pass kPass>
  SetupResult add(const SnappedVertex v[3], int64_t area2, uint32_t prim, int32_t clip_poly,
                  const uint8_t fan[3]);
  SetupResult to_sink(const SnappedVertex v[3], int64_t area2, uint32_t prim,
                      const ClipPolygon* poly, const uint8_t fan[3]);
  SetupResult draw_piece(const SnappedVertex v[3], int64_t area2, uint32_t prim, int32_t clip_poly,
                         const uint8_t fan[3]);
  bool above_or_left(const SnappedVertex v[3]) const;
  [[gnu::always_inline]] bool outside_window(const SnappedVertex& a, const SnappedVertex& b,
                                             const SnappedVertex& c) const;
  bool bin(uint32_t setup_index);
  void append(uint32_t tile, uint32_t setup_index);  // to the tile's bin, counted
  void count(SetupResult result);

  RasterConfig config_{};
  SetupState setup_state_{};
  uint32_t tiles_x_ = 0, tiles_y_ = 0;              // the current window's
  uint32_t frame_tiles_x_ = 0, frame_tiles_y_ = 0;  // the frame's
  uint32_t window_x0_ = 0, window_y0_ = 0;          // the window's first tile column and row
  int32_t origin_x_ = 0, origin_y_ = 0;             // its first pixel column and row
  bool offset_window_ = false;                      // either is not 0
  bool windowed_ = false;  // the window is not the whole frame (outside_window can refuse)
  TriangleSink sink_{};    // immediate's
  // The window's reach in subpixels: a triangle whose vertices all lie below lo or all above hi
  // on an axis has no sample inside it (outside_window), what add() and setup would decide.
  int32_t reach_x_lo_ = 0, reach_x_hi_ = 0, reach_y_lo_ = 0, reach_y_hi_ = 0;
  int32_t carry_y_lo_ = 0;  // reach_y_lo_ of the window's rows below it (submit_snapped_strip)

  VertexState* vertex_states_ = nullptr;
  TriangleSetup* setups_ = nullptr;
  ClipPolygon* polygons_ = nullptr;
  BinPool bins_;
  uint32_t setup_count_ = 0;
  uint32_t polygon_count_ = 0;
  size_t arena_used_ = 0;

  ClipPlane planes_[kMaxClipPlanes + 4]{};  // clip planes, then the 4 viewport sides
  bool symmetric_viewport_ = false;         // its sides are h (w +- x), h' (w +- y): outcode()
  FrameStats stats_{};
};

}  // namespace SPECTRAST_TILE_NAMESPACE
}  // namespace spectrast::raster
