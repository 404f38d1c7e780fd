// The simulator running the firmware component (--firmware): its frames are the firmware's, bit
// for bit (the hashes runtime_sequence prints, which the MPS2 images' tests compare with theirs),
// and its display holds the runtime's frame in the board's layout and stride.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "boards/firmware/sequence.h"
#include "boards/firmware/sequence_config.h"
#include "boards/runtime_display.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("spectrast-simfw-" + std::to_string(::getpid()) + "-" + name);
}

std::string hash_lines(const std::string& output) {
  std::istringstream in(output);
  std::string line, kept;
  while (std::getline(in, line))
    if (line.rfind("frame ", 0) == 0 && line.find(" hash ") != std::string::npos)
      kept += line + "\n";
  return kept;
}

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path board_file(const std::string& name, int w, int h, const std::string& format, int stride) {
  const fs::path p = temp(name + ".json");
  std::ofstream(p) << R"({"name": "t", "display": {"width": )" << w << R"(, "height": )" << h
                   << R"(, "format": ")" << format << R"(", "stride": )" << stride
                   << R"(}, "gpio": {"frame_start": {"chip": "sim", "name": "fs"},
                   "frame_done": {"chip": "sim", "name": "fd"}}, "fps": 30})";
  return p;
}

TEST(SimFirmware, ShowsTheFirmwaresSequenceBitForBit) {
  const CommandResult host =
      run_command(std::string(SPECTRAST_RUNTIME_SEQUENCE) + " " + SPECTRAST_SEQUENCE_PACK);
  ASSERT_EQ(host.status, 0) << host.output;
  const std::string want = hash_lines(host.output);
  ASSERT_NE(want.find("frame 35 hash"), std::string::npos) << host.output;
  const fs::path fb = temp("seq.fb");
  for (const std::string& input : {std::string(SPECTRAST_SEQUENCE_PACK),
                                   std::string(SPECTRAST_SOURCE) + "/scenes/mcu-sequence.json"}) {
    const CommandResult sim = run_command(
        std::string(SPECTRAST_SIM) + " --board " + SPECTRAST_SOURCE + "/boards/host-sim.json " +
        input + " --firmware --hashes --frames 36 --headless --fb " + fb.string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    EXPECT_EQ(hash_lines(sim.output), want) << input;
  }
  fs::remove(fb);
}

// --light-spectrum re-bakes light 0 in the component (spectrum_bake.h): the frames are those of
// the scene lit by that spectrum and baked on the host (its coefficients agree to 5.5e-7 of the
// largest, tests/runtime/spectrum_bake_test.cpp, and these frames come out the same pixels);
// a pack without spectra, or a name the library does not have, is an error.
TEST(SimFirmware, ALightSpectrumReplacedOnTheDeviceDrawsTheScenesFrames) {
  const fs::path fb = temp("spectrum.fb"), scene_a = temp("seq-a.json");
  std::ifstream in(std::string(SPECTRAST_SOURCE) + "/scenes/mcu-sequence.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\"CIE-D65\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "\"CIE-A\"");
  std::ofstream(scene_a) << text;
  const std::string sim =
      std::string(SPECTRAST_SIM) + " --board " + SPECTRAST_SOURCE + "/boards/host-sim.json ";
  const std::string frames = " --firmware --hashes --frames 6 --headless --fb " + fb.string();
  const CommandResult rebaked = run_command(sim + SPECTRAST_SOURCE + "/scenes/mcu-sequence.json" +
                                            frames + " --light-spectrum CIE-A");
  const CommandResult host = run_command(sim + scene_a.string() + frames);
  const CommandResult d65 =
      run_command(sim + SPECTRAST_SOURCE + "/scenes/mcu-sequence.json" + frames);
  ASSERT_EQ(rebaked.status, 0) << rebaked.output;
  ASSERT_EQ(host.status, 0) << host.output;
  EXPECT_EQ(hash_lines(rebaked.output), hash_lines(host.output));
  EXPECT_NE(hash_lines(rebaked.output), hash_lines(d65.output));
  const CommandResult unknown = run_command(sim + SPECTRAST_SOURCE + "/scenes/mcu-sequence.json" +
                                            frames + " --light-spectrum CIE-Q");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.output.find("unknown spectrum \"CIE-Q\""), std::string::npos) << unknown.output;
  fs::remove(fb);
  fs::remove(scene_a);
}

// A whole frame of the pack's animation (frame `index`) as the runtime renders it here in
// `format`, rows without padding.
std::vector<uint8_t> runtime_frame(const runtime::AssetPack& pack, int w, int h,
                                   runtime::PixelFormat format, uint32_t index) {
  runtime::RuntimeConfig c = firmware::sequence_config(pack, runtime::OutputMode::kFrame);
  c.width = w, c.height = h;
  c.format = format;
  std::vector<uint64_t> memory((runtime::Renderer::memory_bytes(c, pack) + 7) / 8);
  runtime::Renderer r;
  EXPECT_EQ(r.init(c, pack, memory.data(), memory.size() * 8), runtime::InitError::kOk);
  runtime::AnimationFrame f;
  runtime::animation_frame(pack, w, h, index, &f);
  const int row = w * runtime::bytes_per_pixel(format);
  std::vector<uint8_t> frame(size_t(row) * h);
  EXPECT_EQ(r.render(f.input, frame.data(), row).status, runtime::FrameStatus::kOk);
  return frame;
}

// The simulator's XRGB8888 display, its stride padded, against the last of its frames rendered
// here: the same bytes, the padding untouched.
TEST(SimFirmware, TheDisplayHoldsTheRuntimesFrameAtItsStride) {
  std::vector<uint64_t> storage;
  runtime::AssetPack pack;
  ASSERT_EQ(boards::open_pack_file(SPECTRAST_SEQUENCE_PACK, &storage, &pack), "");
  const int w = 96, h = 72, stride = w * 4 + 40;
  const fs::path board = board_file("xrgb", w, h, "XRGB8888", stride), fb = temp("xrgb.fb");
  const CommandResult sim = run_command(std::string(SPECTRAST_SIM) + " --board " + board.string() +
                                        " " + SPECTRAST_SEQUENCE_PACK +
                                        " --firmware --frames 4 --headless --fb " + fb.string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const std::vector<uint8_t> got = read_bytes(fb);
  ASSERT_EQ(got.size(), size_t(stride) * h);
  const std::vector<uint8_t> want = runtime_frame(pack, w, h, runtime::PixelFormat::kXrgb8888, 3);
  size_t differ = 0, lit = 0;
  for (int y = 0; y < h; ++y) {
    differ += std::memcmp(&got[size_t(y) * stride], &want[size_t(y) * w * 4], size_t(w) * 4) != 0;
    for (int k = w * 4; k < stride; ++k) differ += got[size_t(y) * stride + k] != 0;
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &want[size_t(y) * w * 4 + size_t(x) * 4];
      lit += (p[0] | p[1] | p[2]) != 0;
    }
  }
  EXPECT_EQ(differ, 0u) << "rows or padding bytes that differ";
  EXPECT_GT(lit, size_t(w * h / 20)) << "the frame is mostly black";
  fs::remove(board);
  fs::remove(fb);
}

// A layout the runtime does not write (BGR565, as some fbdev panels report): each pixel is the
// RGB888 frame's channels rounded to 5, 6 and 5 bits in the display's fields.
TEST(SimFirmware, ALayoutTheRuntimeDoesNotWriteIsRepacked) {
  std::vector<uint64_t> storage;
  runtime::AssetPack pack;
  ASSERT_EQ(boards::open_pack_file(SPECTRAST_SEQUENCE_PACK, &storage, &pack), "");
  const int w = 80, h = 64, stride = w * 2 + 8;
  platform::DisplayGeometry g;
  g.width = w, g.height = h, g.stride = stride;
  g.layout = platform::kLayoutBgr565;
  boards::RuntimeDisplay display;
  ASSERT_EQ(display.init(pack, g), "");
  EXPECT_TRUE(display.repacks());
  std::vector<uint8_t> got(size_t(stride) * h, 0);
  ASSERT_EQ(display.render_animation(0, got.data(), nullptr).status, runtime::FrameStatus::kOk);
  const std::vector<uint8_t> rgb = runtime_frame(pack, w, h, runtime::PixelFormat::kRgb888, 0);
  size_t differ = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &got[size_t(y) * stride + size_t(x) * 2];
      const uint8_t* q = &rgb[(size_t(y) * w + x) * 3];
      const uint32_t v = uint32_t(p[0]) | uint32_t(p[1]) << 8;
      const uint32_t r5 = (q[0] * 31u + 127) / 255, g6 = (q[1] * 63u + 127) / 255,
                     b5 = (q[2] * 31u + 127) / 255;
      differ += v != (b5 << 11 | g6 << 5 | r5);
    }
  }
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace spectrast::test
