// Does not compile, on purpose (tests/raster/CMakeLists.txt:
// a_misspelt_tile_hook_does_not_compile): a shader names the shade_to hook but defines it with
// another signature, which a bare requires-expression would have taken as "no hook" and shaded
// through the slow path. The tile contract (raster/tile_contract.h) refuses it with its message
// instead. KIND chooses the mistake: 1 a hook named but misspelt, 2 a hook defined but not named.
#include "raster/tile_renderer.h"

namespace {

using spectrast::raster::Fragment;

struct Shader {
  using Color = int;
#if KIND == 1
  static constexpr spectrast::raster::ShaderHooks kTileHooks{.shade_to = true};
  void shade_into(const Fragment&, Color* out) const {
    *out = 1;
  }  // not shade_to
#else
  void shade_to(const Fragment&, Color* out) const {
    *out = 1;
  }  // not named in kTileHooks
#endif
  Color clear_color() const {
    return 0;
  }
  Color shade(const Fragment&) const {
    return 1;
  }
  Color resolve(const Color* c, int) const {
    return c[0];
  }
};
struct Target {
  void store(int32_t, int32_t, const int&) {}
};

}  // namespace

static_assert(spectrast::raster::check_tile_contract<Shader, Target>());
