// The firmware image (the scene baked at build time, rendered with the fixed-point path into an
// RGB565 framebuffer) against the host renderer, and what the image links.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "apps/cli_common.h"
#include "boards/firmware/pack565.h"
#include "tests/support/firmware_reference.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

std::string output_of(const std::string& cmd) {
  return run_command(cmd).output;
}

TEST(Firmware, FrameHashEqualsTheHostRenderersFixedFrame) {
  const std::string out = output_of(SPECTRAST_FIRMWARE_HOST);
  const size_t at = out.find("hash ");
  ASSERT_NE(at, std::string::npos) << out;
  const uint64_t firmware_hash = std::stoull(out.substr(at + 5, 16), nullptr, 16);
  EXPECT_EQ(out.find("INCOMPLETE"), std::string::npos) << out;

  const PackedFrame f = host_firmware_frame(SPECTRAST_FIRMWARE_SCENE, platform::kLayoutRgb565);
  std::vector<uint16_t> fb(size_t(f.width) * f.height);
  size_t lit = 0;
  for (size_t i = 0; i < fb.size(); ++i) {
    fb[i] = uint16_t(f.bytes[2 * i] | (f.bytes[2 * i + 1] << 8));
    lit += fb[i] != 0;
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
