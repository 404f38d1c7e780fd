// libFuzzer target: the rasterizer fed raw bytes as triangles (any float, NaN and infinities
// included), window or clip space, 1x or 4x. Checks its own promises: every submitted triangle
// accounted for, no sample written outside the viewport.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "raster/rasterizer.h"
#include "raster/tile_renderer.h"

namespace {

struct Shader {
  using Color = uint8_t;
  int32_t width, height;
  Color clear_color() const { return 0; }
  Color shade(const spectrast::raster::Fragment& f) const {
    if (f.x < 0 || f.y < 0 || f.x >= width || f.y >= height) __builtin_trap();
    return 1;
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct Target {
  void store(int32_t, int32_t, const uint8_t&) {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace spectrast::raster;
  if (size < 4) return 0;
  RasterConfig c;
  c.width = 1 + data[0] % 200;
  c.height = 1 + data[1] % 150;
  c.samples = (data[2] & 1) ? 4 : 1;
  c.cull = static_cast<CullMode>((data[2] >> 1) % 3);
  const bool clip = data[2] & 8;
  c.depth_func = static_cast<DepthFunc>((data[3]) % 3);
  c.max_vertices_per_submit = 4096;
  c.max_triangles = 8192;
  c.max_clipped = 512;
  c.bin_chunks = 2048;
  std::vector<unsigned char> arena(Rasterizer::arena_bytes(c));
  Rasterizer r;
  if (r.init(c, arena.data(), arena.size()) != ConfigError::kOk) __builtin_trap();
  data += 4;
  size -= 4;
  const size_t floats = std::min<size_t>(size / 4, 4 * 4096);
  std::vector<float> f(floats);
  if (floats > 0) std::memcpy(f.data(), data, floats * 4);
  std::vector<uint32_t> idx;
  r.begin_frame();
  if (clip) {
    std::vector<ClipVertex> v(floats / 4);
    for (size_t i = 0; i < v.size(); ++i)
      v[i] = {f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]};
    for (uint32_t i = 0; i + 2 < v.size(); i += 3) idx.insert(idx.end(), {i, i + 1, i + 2});
    r.submit_clip(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3), 0);
  } else {
    std::vector<WindowVertex> v(floats / 3);
    for (size_t i = 0; i < v.size(); ++i) v[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    for (uint32_t i = 0; i + 2 < v.size(); i += 3) idx.insert(idx.end(), {i, i + 1, i + 2});
    r.submit_window(v.data(), uint32_t(v.size()), idx.data(), uint32_t(idx.size() / 3), 0);
  }
  if (r.stats().submitted != r.stats().accounted()) __builtin_trap();
  std::vector<unsigned char> ws(tile_workspace_bytes<uint8_t>(c));
  const Shader shader{c.width, c.height};
  Target t;
  for (uint32_t tile = 0; tile < r.tile_count(); ++tile) render_tile(r, tile, ws.data(), shader, t);
  return 0;
}
