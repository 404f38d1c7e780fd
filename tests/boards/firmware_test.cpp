// The firmware image (the scene baked at build time, rendered with the fixed-point path into an
// RGB565 framebuffer) against the host renderer, and what the image links.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "apps/cli_common.h"
#include "boards/firmware/pack565.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

std::string output_of(const std::string& cmd) { return run_command(cmd).output; }

TEST(Firmware, FrameHashEqualsTheHostRenderersFixedFrame) {
  const std::string out = output_of(SPECTRAST_FIRMWARE_HOST);
  const size_t at = out.find("hash ");
  ASSERT_NE(at, std::string::npos) << out;
  const uint64_t firmware_hash = std::stoull(out.substr(at + 5, 16), nullptr, 16);
  EXPECT_EQ(out.find("INCOMPLETE"), std::string::npos) << out;

  const auto lib = apps::load_library();
  auto s = scene::load_scene(SPECTRAST_FIRMWARE_SCENE, *lib);
  scene::RenderOptions o;
  o.mode = spectral::ModeSpec{spectral::Mode::kBaked, 0};
  o.numeric = scene::Numeric::kFixed;
  o.width = firmware::kScene.width;
  o.height = firmware::kScene.height;
  o.threads = 2;  // the firmware runs one tile at a time; the frame must not care
  scene::Renderer r(*s, o);
  scene::Frame f;
  r.render(f);
  std::vector<uint16_t> fb(size_t(f.width) * f.height);
  size_t lit = 0;
  for (int32_t y = 0; y < f.height; ++y) {
    for (int32_t x = 0; x < f.width; ++x) {
      const size_t i = size_t(y) * f.width + x;
      fb[i] = firmware::pack565({f.rgb24[3 * i], f.rgb24[3 * i + 1], f.rgb24[3 * i + 2]}, x, y);
      lit += fb[i] != 0;
    }
  }
  EXPECT_GT(lit, fb.size() / 2);
  EXPECT_EQ(firmware::frame_hash(fb.data(), uint32_t(fb.size())), firmware_hash) << out;
}

TEST(Firmware, LinksOnlyTheKernelsItsSceneUses) {
  const std::string symbols = output_of(std::string("nm -C ") + SPECTRAST_FIRMWARE_HOST);
  std::set<std::string> kernels;
  for (size_t at = symbols.find("shade_baked<"); at != std::string::npos;
       at = symbols.find("shade_baked<", at + 1)) {
    kernels.insert(symbols.substr(at, symbols.find('>', at) - at + 1));
  }
  // The default scene: Lambert patches and floor, Blinn gold and copper, Phong aluminium.
  EXPECT_EQ(kernels.size(), 3u) << symbols.substr(0, 2000);
  EXPECT_EQ(symbols.find("shade_sampled<"), std::string::npos);
  EXPECT_EQ(symbols.find("shade_spectral"), std::string::npos);   // no float spectral kernels
  EXPECT_EQ(symbols.find("FramePlan"), std::string::npos);        // no run-time plan
  EXPECT_EQ(symbols.find("SpectralLibrary"), std::string::npos);  // no data files
}

}  // namespace
}  // namespace spectrast::test
