// The end of a tile's job (tile_renderer.h): its colour samples into the frame through the
// Target, a pixel at a time (with the shader's MSAA resolve) or a row at a time where the Target
// takes rows and there is one sample per pixel.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/limits.h"
#include "raster/tile_contract.h"

namespace spectrast::raster::detail {

// A tile no triangle touches: every pixel the clear colour, without its buffers (a resolve of
// clear samples is the clear colour itself). `scratch` holds kTilePx colours.
template <class Shader, class Target>
void store_clear(const TileArea& a, int samples, const Shader& shader,
                 const typename Shader::Color& clear, typename Shader::Color* scratch,
                 Target& target) {
  using Color = typename Shader::Color;
  Color pixel = clear;
  if (samples > 1) {
    for (int s = 0; s < samples; ++s) scratch[s] = clear;
    pixel = shader.resolve(scratch, samples);
  }
  if constexpr (target_hooks<Target>().store_fill) {
    target.store_fill(a, pixel);
  } else if constexpr (target_hooks<Target>().store_row) {
    for (int32_t x = a.x0; x < a.x1; ++x) scratch[x - a.x0] = pixel;
    for (int32_t y = a.y0; y < a.y1; ++y) target.store_row(a.x0, y, scratch, a.x1 - a.x0);
  } else {
    for (int32_t y = a.y0; y < a.y1; ++y) {
      for (int32_t x = a.x0; x < a.x1; ++x) target.store(x, y, pixel);
    }
  }
}

// The tile's colour buffer (kTilePx x kTilePx pixels of `samples` samples, row by row) into the
// frame.
template <class Shader, class Target>
void resolve_tile(const TileArea& a, int samples, const Shader& shader,
                  const typename Shader::Color* color, Target& target) {
  if constexpr (target_hooks<Target>().store_row) {
    if (samples == 1) {
      for (int32_t y = a.y0; y < a.y1; ++y)
        target.store_row(a.x0, y, &color[static_cast<size_t>(y - a.y0) * kTilePx], a.x1 - a.x0);
      return;
    }
  }
  for (int32_t y = a.y0; y < a.y1; ++y) {
    for (int32_t x = a.x0; x < a.x1; ++x) {
      const auto* c = &color[(static_cast<size_t>(y - a.y0) * kTilePx + (x - a.x0)) * samples];
      if (samples == 1) {
        target.store(x, y, c[0]);
      } else {
        target.store(x, y, shader.resolve(c, samples));
      }
    }
  }
}

}  // namespace spectrast::raster::detail
