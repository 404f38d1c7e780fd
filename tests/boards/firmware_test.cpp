// The firmware image (the scene baked at build time, rendered with the fixed-point path into an
// RGB565 framebuffer) against the host renderer, and what the image links.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "apps/cli_common.h"
#include "boards/firmware/pixel_pack.h"
#include "tests/support/firmware_reference.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

std::string output_of(const std::string& cmd) {
  return run_command(cmd).output;
}

// Built twice (tests/boards/CMakeLists.txt): with the boards' scene (the exact tier) and with the
// microcontroller budget's scene (the fast tier), each linking its own baked scene.
TEST(Firmware, FrameHashEqualsTheHostRenderersFixedFrame) {
  const std::string out = output_of(SPECTRAST_FIRMWARE_HOST);
  const size_t at = out.find("hash ");
  ASSERT_NE(at, std::string::npos) << out;
  const uint64_t firmware_hash = std::stoull(out.substr(at + 5, 16), nullptr, 16);
  EXPECT_EQ(out.find("INCOMPLETE"), std::string::npos) << out;

  const PackedFrame f = host_firmware_frame(SPECTRAST_FIRMWARE_SCENE, platform::kLayoutRgb565, 0,
                                            apps::parse_numeric(SPECTRAST_FIRMWARE_NUMERIC));
  size_t lit = 0;
  for (size_t i = 0; i < f.bytes.size(); i += 2) lit += (f.bytes[i] | f.bytes[i + 1]) != 0;
  EXPECT_GT(lit, f.bytes.size() / 8);  // more than a quarter of the pixels: not a blank frame
  EXPECT_EQ(firmware::fnv1a(firmware::kFnvOffset, f.bytes.data(), uint32_t(f.bytes.size())),
            firmware_hash)
      << out;
}

// The RGB565 rows' packer (pre-quantised tables, the dither's round-up as an add and a shift)
// against the generic layout packer, for every table entry at every Bayer position, and for
// channels outside [0, 1) (lut_index's clamps).
TEST(Firmware, Rgb565PackerGivesTheLayoutPackersPixels) {
  std::vector<int32_t> values;
  for (int32_t i = 0; i <= 4096; ++i) values.push_back(i << 12), values.push_back((i << 12) + 4095);
  for (const int32_t v : {-1, INT32_MIN, 1 << 24, (1 << 24) + 1, INT32_MAX}) values.push_back(v);
  size_t checked = 0;
  for (size_t k = 0; k < values.size(); ++k) {
    // Three different channels at once: this value, and two others from the list.
    const firmware::fx::Rgb24 c{values[k], values[(k * 7 + 3) % values.size()],
                                values[(k * 13 + 5) % values.size()]};
    for (int32_t y = 0; y < 4; ++y) {
      for (int32_t x = 0; x < 4; ++x) {
        ASSERT_EQ(firmware::pack_rgb565(c, x, y),
                  firmware::pack_layout(platform::kLayoutRgb565, c, x, y))
            << c.r << " " << c.g << " " << c.b << " at " << x << ", " << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 130000u);
}

#ifndef SPECTRAST_FIRMWARE_BUDGET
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
#else
// The fast kernel compiles into shade_at (flattened): what shows it is its per-material cos^n
// table, and the exact tier's kernels and power series are absent.
TEST(Firmware, BudgetImageLinksOnlyTheFastTier) {
  const std::string symbols = output_of(std::string("nm -C ") + SPECTRAST_FIRMWARE_HOST);
  EXPECT_NE(symbols.find("kPower0"), std::string::npos);
  EXPECT_EQ(symbols.find("shade_baked<"), std::string::npos);  // no exact tier
  EXPECT_EQ(symbols.find("pow_q30"), std::string::npos);       // no power series
}
#endif

}  // namespace
}  // namespace spectrast::test
