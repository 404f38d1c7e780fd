// The firmware scene's frame as the host renderer makes it (baked, in the fixed-point tier the
// firmware was baked for), packed into a
// pixel layout the way a board's display holds it: the independent side of every firmware check.
#pragma once

#include <cstdint>
#include <vector>

#include "apps/cli_common.h"
#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/pixel_pack.h"

namespace spectrast::test {

struct PackedFrame {
  int32_t width = 0, height = 0, stride = 0;
  std::vector<uint8_t> bytes;  // height rows of stride bytes
};

inline PackedFrame host_firmware_frame(const char* scene_path, const platform::PixelLayout& l,
                                       int32_t stride = 0,
                                       scene::Numeric numeric = scene::Numeric::kFixed) {
  const auto lib = apps::load_library();
  auto s = scene::load_scene(scene_path, *lib);
  scene::RenderOptions o;
  o.mode = spectral::ModeSpec{spectral::Mode::kBaked, 0};
  o.numeric = numeric;
  o.width = firmware::kScene.width;
  o.height = firmware::kScene.height;
  o.threads = 2;  // the firmware runs one tile at a time; the frame must not care
  scene::Renderer r(*s, o);
  scene::Frame f;
  r.render(f);
  PackedFrame p;
  p.width = f.width;
  p.height = f.height;
  p.stride = stride != 0 ? stride : f.width * l.bytes_per_pixel();
  p.bytes.assign(size_t(p.stride) * p.height, 0);
  for (int32_t y = 0; y < f.height; ++y) {
    for (int32_t x = 0; x < f.width; ++x) {
      const size_t i = size_t(y) * f.width + x;
      const spectral::fixed::Rgb24 c{f.rgb24[3 * i], f.rgb24[3 * i + 1], f.rgb24[3 * i + 2]};
      platform::store_pixel(l, firmware::pack_layout(l, c, x, y),
                            &p.bytes[size_t(y) * p.stride + size_t(x) * l.bytes_per_pixel()]);
    }
  }
  return p;
}

}  // namespace spectrast::test
