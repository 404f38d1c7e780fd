// spectrast-board, the firmware on a Linux board, run on this host against a mapped display and
// simulated lines: the firmware component's frames are the sequence's (the hashes
// runtime_sequence and the MPS2 images print), the baked image's frame the host renderer's; and
// every way a profile's devices can be missing: each an error naming the device or line, never a
// hang.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tests/support/firmware_reference.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("spectrast-board-" + std::to_string(::getpid()) + "-" + name);
}

CommandResult run_board(const std::string& display, const std::string& gpio,
                        const std::string& extra = "") {
  const fs::path profile = temp("profile.json");
  std::ofstream(profile) << R"({"name": "t", "display": )" << display << R"(, "gpio": )" << gpio
                         << "}";
  return run_command(std::string(SPECTRAST_BOARD) + " " + profile.string() + " " + extra);
}

const std::string kSimLines =
    R"({"frame_start": {"chip": "sim", "name": "fs"}, "frame_done": {"chip": "sim", "name": "fd"}})";

std::string hash_lines(const std::string& output, bool board) {
  std::istringstream in(output);
  std::string line, kept;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string word, index, size, key, hash;
    w >> word >> index;
    if (board && word == "FRAME" && (w >> size >> key >> hash)) {
      kept += "frame " + index + " hash " + hash + "\n";
    } else if (!board && word == "frame" && (w >> key >> hash) && key == "hash") {
      kept += "frame " + index + " hash " + hash + "\n";
    }
  }
  return kept;
}

TEST(BoardApp, TheFirmwareComponentShowsTheSequencesFrames) {
  const fs::path fb = temp("seq.fb");
  const CommandResult r = run_board(
      R"({"width": 320, "height": 240, "format": "RGB565", "device": ")" + fb.string() + "\"}",
      kSimLines, "--frames 36");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("the firmware component"), std::string::npos) << r.output;
  const CommandResult host =
      run_command(std::string(SPECTRAST_RUNTIME_SEQUENCE) + " " + SPECTRAST_SEQUENCE_PACK);
  ASSERT_EQ(host.status, 0) << host.output;
  const std::string want = hash_lines(host.output, false);
  EXPECT_NE(want.find("frame 35 hash"), std::string::npos) << host.output;
  EXPECT_EQ(hash_lines(r.output, true), want);
  // The same from the pack as a file, and a pack that is not one is refused by name.
  const CommandResult file = run_board(
      R"({"width": 320, "height": 240, "format": "RGB565", "device": ")" + fb.string() + "\"}",
      kSimLines, std::string("--frames 36 --pack ") + SPECTRAST_SEQUENCE_PACK);
  EXPECT_EQ(hash_lines(file.output, true), want);
  const fs::path junk = temp("junk.spak");
  std::ofstream(junk) << "not a pack";
  const CommandResult bad = run_board(
      R"({"width": 320, "height": 240, "format": "RGB565", "device": ")" + fb.string() + "\"}",
      kSimLines, "--pack " + junk.string());
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find(junk.string() + ": not a usable asset pack"), std::string::npos)
      << bad.output;
  fs::remove(fb);
  fs::remove(junk);
}

TEST(BoardApp, RendersTheHostsFrameIntoAMappedXrgbDisplay) {
  const fs::path fb = temp("xrgb.fb"), vcd = temp("lines.vcd");
  const int32_t stride = 160 * 4 + 64;
  const CommandResult r =
      run_board(R"({"width": 160, "height": 120, "format": "XRGB8888", "stride": )" +
                    std::to_string(stride) + R"(, "device": ")" + fb.string() + "\"}",
                kSimLines, "--baked --frames 2 --vcd " + vcd.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("FRAME 1 160x120 hash"), std::string::npos) << r.output;
  std::ifstream in(fb, std::ios::binary);
  const std::vector<uint8_t> got((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  const PackedFrame want =
      host_firmware_frame(SPECTRAST_FIRMWARE_SCENE, platform::kLayoutXrgb8888, stride);
  ASSERT_EQ(got.size(), want.bytes.size());
  size_t differ = 0;
  for (size_t i = 0; i < got.size(); ++i) differ += got[i] != want.bytes[i];
  EXPECT_EQ(differ, 0u) << "bytes that differ from the host renderer's frame";
  std::ifstream v(vcd);
  const std::string dump((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  EXPECT_NE(dump.find("$var wire 1"), std::string::npos);
  fs::remove(fb);
  fs::remove(vcd);
}

TEST(BoardApp, AMissingGpioChipNamesTheLineAndTheChipsThatExist) {
  const CommandResult r = run_board(
      R"({"width": 160, "height": 120, "format": "RGB565", "device": ")" + temp("a.fb").string() +
          "\"}",
      R"({"frame_start": {"chip": "gpiochip99", "offset": 4}, "frame_done": {"chip": "sim", "name": "fd"}})");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("frame_start (gpiochip99 line 4): no GPIO chip \"gpiochip99\""),
            std::string::npos)
      << r.output;
  const bool lists_chips = r.output.find("chips here:") != std::string::npos ||
                           r.output.find("this machine has no GPIO chips") != std::string::npos;
  EXPECT_TRUE(lists_chips) << r.output;
  fs::remove(temp("a.fb"));
}

TEST(BoardApp, AnUnknownLineNameIsAnError) {
  const CommandResult r = run_board(
      R"({"width": 160, "height": 120, "format": "RGB565", "device": ")" + temp("b.fb").string() +
          "\"}",
      R"({"frame_start": {"chip": "sim", "name": "fs"}, "frame_done": {"name": "LCD_FRAME_DONE"}})");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("frame_done (line \"LCD_FRAME_DONE\"): no GPIO line is named"),
            std::string::npos)
      << r.output;
  fs::remove(temp("b.fb"));
}

TEST(BoardApp, AnInputOnAnOutputsLineIsRefusedWithItsJsonPath) {
  const CommandResult r = run_board(
      R"({"width": 160, "height": 120, "format": "RGB565"})",
      R"({"frame_start": {"chip": "gpiochip0", "offset": 1}, "frame_done": {"chip": "gpiochip0", "offset": 2},
          "tearing_effect": {"chip": "gpiochip0", "offset": 2}})");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("/gpio/tearing_effect: an input cannot be a line"), std::string::npos)
      << r.output;
}

TEST(BoardApp, AMissingFramebufferSaysWhatToDo) {
  const CommandResult r = run_board(
      R"({"type": "fbdev", "device": "/dev/no-such-fb7", "width": 160, "height": 120})", kSimLines);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("/dev/no-such-fb7: cannot open framebuffer"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("spectrast-sim --headless"), std::string::npos) << r.output;
}

TEST(BoardApp, AnFbdevProfileDoesNotTakeAFormat) {
  const CommandResult r = run_board(
      R"({"type": "fbdev", "device": "/dev/fb0", "width": 160, "height": 120, "format": "RGB565"})",
      kSimLines);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("/display/format: an fbdev display takes this from the driver"),
            std::string::npos)
      << r.output;
}

TEST(BoardApp, AProfileForAnotherFrameSizeIsRefusedByTheBakedImage) {
  const CommandResult r =
      run_board(R"({"width": 320, "height": 240, "format": "RGB565"})", kSimLines, "--baked");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("the baked image renders 160x120"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace spectrast::test
