// What the tile renderer (tile_renderer.h) takes from a Shader and a Target, as concepts, and
// which of their optional hooks it uses. A type names the hooks it provides in a constant
// (kTileHooks, below) and the renderer checks, with static_assert, that the named hooks exist
// with their signatures and that no hook exists unnamed: a misspelt or mistyped hook is a
// compile error instead of a silent slow path.
//
//   Shader (TileShader): using Color = ...;
//           Color clear_color() const;
//           Color shade(const Fragment&) const;
//           Color resolve(const Color* samples, int count) const;  // MSAA average
//     ShaderHooks::shade_to:    void shade_to(const Fragment&, Color* out) const;
//           shade() writing straight into the tile's sample, used instead of it
//     ShaderHooks::shade_block: void shade_block(const FragmentBlock& b, Color* out) const;
//           b.count <= kFragmentBlock fragments of one triangle at once (SIMD shading,
//           fragment_block.h): fragments shaded once per pixel are queued and shaded in blocks
//   Target (TileTarget): void store(int32_t x, int32_t y, const Color&);  // one call a pixel
//     TargetHooks::store_row:  void store_row(int32_t x, int32_t y, const Color* c, int32_t n);
//           n pixels from x, without MSAA
//     TargetHooks::store_fill: void store_fill(const TileArea& a, const Color& c);
//           every pixel of a
//     TargetHooks::shade_direct (with store_fill): bool shades_direct() const;
//                                                  void shade_direct(const Shader&, const
//                                                  Fragment&);
//           one sample a pixel: when shades_direct(), the tile keeps no colour buffer: its area
//           is filled with the clear colour first, each fragment that passes the depth test is
//           shaded and stored in the frame at once (a later one at the same pixel overwrites
//           it, as it would the buffer's sample), and nothing is resolved
#pragma once

#include <concepts>
#include <cstdint>

#include "raster/fragment_block.h"
#include "raster/limits.h"
#include "raster/vertex.h"

namespace spectrast::raster {

// The frame's pixels [x0, x1) x [y0, y1) that a tile covers (the frame's edge cuts the last ones).
struct TileArea {
  int32_t x0, y0, x1, y1;
};
inline TileArea tile_area(int32_t x0, int32_t y0, int32_t width, int32_t height) {
  return {x0, y0, x0 + kTilePx < width ? x0 + kTilePx : width,
          y0 + kTilePx < height ? y0 + kTilePx : height};
}

struct ShaderHooks {
  bool shade_to = false;
  bool shade_block = false;
};
struct TargetHooks {
  bool store_row = false;
  bool store_fill = false;
  bool shade_direct = false;
};

template <class S>
concept TileShader = requires(const S& s, const Fragment& f, const typename S::Color* c) {
  { s.clear_color() } -> std::convertible_to<typename S::Color>;
  { s.shade(f) } -> std::convertible_to<typename S::Color>;
  { s.resolve(c, 1) } -> std::convertible_to<typename S::Color>;
};
template <class S>
concept InPlaceShader = TileShader<S> &&
    requires(const S& s, const Fragment& f, typename S::Color* out) {
  s.shade_to(f, out);
};
template <class S>
concept BlockShader = TileShader<S> &&
    requires(const S& s, const FragmentBlock& b, typename S::Color* out) {
  s.shade_block(b, out);
};

template <class T, class Color>
concept TileTarget = requires(T& t, const Color& c) {
  t.store(int32_t{0}, int32_t{0}, c);
};
template <class T, class Color>
concept RowTarget = TileTarget<T, Color> && requires(T& t, const Color* c) {
  t.store_row(int32_t{0}, int32_t{0}, c, int32_t{0});
};
template <class T, class Color>
concept FillTarget = TileTarget<T, Color> && requires(T& t, const Color& c) {
  t.store_fill(TileArea{}, c);
};
template <class T, class Shader>
concept DirectTarget = FillTarget<T, typename Shader::Color> &&
    requires(T& t, const T& ct, const Shader& s, const Fragment& f) {
  { ct.shades_direct() } -> std::convertible_to<bool>;
  t.shade_direct(s, f);
};

// The hooks a type names (its kTileHooks, a Hooks), none when it names none.
template <class T, class Hooks>
constexpr Hooks named_hooks() {
  if constexpr (requires { T::kTileHooks; }) {
    return T::kTileHooks;
  } else {
    return Hooks{};
  }
}
template <class S>
constexpr ShaderHooks shader_hooks() {
  return named_hooks<S, ShaderHooks>();
}
template <class T>
constexpr TargetHooks target_hooks() {
  return named_hooks<T, TargetHooks>();
}

// The checks the tile renderer makes where it takes a Shader and a Target: each named hook is
// there, and each hook there is named.
template <class Shader, class Target>
constexpr bool check_tile_contract() {
  using Color = typename Shader::Color;
  constexpr ShaderHooks s = shader_hooks<Shader>();
  constexpr TargetHooks t = target_hooks<Target>();
  static_assert(TileShader<Shader>, "a tile Shader needs Color, clear_color, shade and resolve");
  static_assert(TileTarget<Target, Color>, "a tile Target needs store(x, y, Color)");
  static_assert(s.shade_to == InPlaceShader<Shader>,
                "Shader: shade_to(const Fragment&, Color*) const and ShaderHooks::shade_to go "
                "together");
  static_assert(s.shade_block == BlockShader<Shader>,
                "Shader: shade_block(const FragmentBlock&, Color*) const and "
                "ShaderHooks::shade_block go together");
  static_assert(t.store_row == RowTarget<Target, Color>,
                "Target: store_row(x, y, const Color*, n) and TargetHooks::store_row go together");
  static_assert(t.store_fill == FillTarget<Target, Color>,
                "Target: store_fill(TileArea, const Color&) and TargetHooks::store_fill go "
                "together");
  static_assert(t.shade_direct == DirectTarget<Target, Shader>,
                "Target: shades_direct() const, shade_direct(Shader, Fragment) (with store_fill) "
                "and TargetHooks::shade_direct go together");
  return true;
}

}  // namespace spectrast::raster
