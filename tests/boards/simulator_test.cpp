// The desktop simulator: its headless framebuffer holds exactly the renderer's frame in the
// board's pixel format (packed here independently), and its VCD records the frames it ran.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/cli_common.h"
#include "tests/support/process.h"

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* output = nullptr) {
  const CommandResult r = run_command(std::string(SPECTRAST_SIM) + " " + args);
  if (output) *output = r.output;
  return r.status;
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("spectrast-sim-" + std::to_string(::getpid()) + "-" + name);
}

const std::string kScene = std::string(SPECTRAST_SOURCE) + "/scenes/tcs-metals-d65.json";

std::string board_json(const std::string& format, int stride) {
  return R"({"name": "t", "display": {"width": 96, "height": 64, "format": ")" + format +
         R"(", "stride": )" + std::to_string(stride) +
         R"(}, "gpio": {"frame_start": {"chip": "sim", "name": "fs"}, "frame_done": {"chip": "sim", "name": "fd"},
         "tearing_effect": {"chip": "sim", "name": "te"}, "te_period_us": 2000, "te_timeout_ms": 20}, "fps": 30})";
}

// Independent packing: IEC 61966-2-1 encode to a 16-bit code; 8-bit rounds, 5/6-bit uses a 4x4
// Bayer threshold.
double encode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return std::floor(e * 65535 + 0.5) / 65535;
}
uint32_t quantise(double v, uint32_t max, int x, int y) {
  static const int bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  const double t = (bayer[y % 4][x % 4] + 0.5) / 16, s = v * max, f = std::floor(s);
  return std::min<uint32_t>(max, uint32_t(f) + (s - f > t));
}

class Framebuffer : public ::testing::TestWithParam<std::tuple<std::string, int, int>> {};

TEST_P(Framebuffer, HoldsTheRenderedFrameInTheBoardsFormat) {
  const auto [format, bpp, stride] = GetParam();
  const fs::path board = temp(format + ".json"), fb = temp(format + ".fb");
  std::ofstream(board) << board_json(format, stride);
  std::string out;
  ASSERT_EQ(run("--board " + board.string() + " " + kScene +
                    " --headless --frames 1 --threads 1 --fb " + fb.string(),
                &out),
            0)
      << out;
  std::ifstream in(fb, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), size_t(stride) * 64);

  const auto lib = apps::load_library();
  auto s = scene::load_scene(kScene, *lib);
  scene::RenderOptions o;
  o.width = 96;
  o.height = 64;
  scene::Renderer r(*s, o);
  scene::Frame f;
  r.render(f);
  size_t nonzero = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 96; ++x) {
      const float* c = &f.rgb[3 * (size_t(y) * 96 + x)];
      const uint8_t* p = &bytes[size_t(y) * stride + size_t(x) * bpp];
      std::vector<uint8_t> want;
      if (format == "RGB565") {
        const uint32_t v = (quantise(encode(c[0]), 31, x, y) << 11) |
                           (quantise(encode(c[1]), 63, x, y) << 5) |
                           quantise(encode(c[2]), 31, x, y);
        want = {uint8_t(v & 0xff), uint8_t(v >> 8)};
      } else {
        const uint8_t rr = uint8_t(encode(c[0]) * 255 + 0.5),
                      gg = uint8_t(encode(c[1]) * 255 + 0.5),
                      bb = uint8_t(encode(c[2]) * 255 + 0.5);
        want = format == "RGB888" ? std::vector<uint8_t>{rr, gg, bb}
                                  : std::vector<uint8_t>{bb, gg, rr, 0};
      }
      for (int k = 0; k < bpp; ++k)
        ASSERT_EQ(p[k], want[k]) << format << " at " << x << "," << y << " byte " << k;
      nonzero += p[0] != 0;
    }
    for (int k = 96 * bpp; k < stride; ++k)
      ASSERT_EQ(bytes[size_t(y) * stride + k], 0) << "stride padding";
  }
  EXPECT_GT(nonzero, 1000u);
  fs::remove(board);
  fs::remove(fb);
}

INSTANTIATE_TEST_SUITE_P(Formats, Framebuffer,
                         ::testing::Values(std::make_tuple("RGB565", 2, 200),
                                           std::make_tuple("RGB888", 3, 300),
                                           std::make_tuple("XRGB8888", 4, 384)));

struct Edge {
  uint64_t t;
  std::string wire;
  int value;
};

// A small VCD reader: identifiers from $var, then #time and value lines.
std::vector<Edge> read_vcd(const fs::path& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> names;
  std::vector<Edge> edges;
  std::string line;
  uint64_t t = 0;
  bool body = false;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string tok;
    w >> tok;
    if (tok == "$var") {
      std::string type, width, id, name;
      w >> type >> width >> id >> name;
      names[id] = name;
    } else if (tok == "$enddefinitions") {
      body = true;
    } else if (body && !tok.empty() && tok[0] == '#') {
      t = std::stoull(tok.substr(1));
    } else if (body && !tok.empty() && (tok[0] == '0' || tok[0] == '1') &&
               names.count(tok.substr(1))) {
      edges.push_back({t, names[tok.substr(1)], tok[0] - '0'});
    }
  }
  return edges;
}

TEST(Simulator, VcdRecordsEveryFrame) {
  const fs::path board = temp("vcd.json"), vcd = temp("frames.vcd"), fb = temp("vcd.fb");
  std::ofstream(board) << board_json("RGB565", 192);
  constexpr int kFrames = 4;
  std::string out;
  ASSERT_EQ(run("--board " + board.string() + " " + kScene + " --headless --frames " +
                    std::to_string(kFrames) + " --vcd " + vcd.string() + " --fb " + fb.string(),
                &out),
            0)
      << out;
  const std::vector<Edge> edges = read_vcd(vcd);
  int starts = 0, dones = 0, te = 0;
  uint64_t last = 0;
  bool rendering = false;
  for (const Edge& e : edges) {
    if (e.t == 0) continue;  // $dumpvars
    EXPECT_GT(e.t, last) << "timestamps increase";
    last = e.t;
    if (e.wire == "frame_start" && e.value == 1) {
      EXPECT_FALSE(rendering);
      rendering = true;
      ++starts;
    } else if (e.wire == "frame_start") {
      rendering = false;
    } else if (e.wire == "frame_done" && e.value == 1) {
      EXPECT_FALSE(rendering) << "frame done comes after the frame";
      ++dones;
    } else if (e.wire == "tearing_effect" && e.value == 1) {
      ++te;
    }
  }
  EXPECT_EQ(starts, kFrames);
  EXPECT_EQ(dones, kFrames);
  EXPECT_EQ(te, kFrames);  // one tearing-effect edge waited for per frame
  EXPECT_NE(out.find("frame time min"), std::string::npos) << out;
  EXPECT_NE(out.find("this host's rate"), std::string::npos) << out;
  // sigrok-cli (installed by scripts/bootstrap.sh) reads the same file as a logic capture.
  {
    const CommandResult sigrok = run_command("sigrok-cli -I vcd -i " + vcd.string() + " --show");
    const std::string& shown = sigrok.output;
    EXPECT_EQ(sigrok.status, 0) << shown;
    EXPECT_NE(shown.find("frame_start"), std::string::npos) << shown;
    EXPECT_NE(shown.find("frame_done"), std::string::npos) << shown;
  }
  fs::remove(board);
  fs::remove(vcd);
  fs::remove(fb);
}

TEST(Simulator, BadBoardProfileIsAClearError) {
  const fs::path board = temp("bad.json");
  std::ofstream(board)
      << R"({"display": {"width": 96, "height": 64, "format": "RGB556"}, "gpio": {}})";
  std::string out;
  EXPECT_NE(run("--board " + board.string() + " " + kScene + " --headless --frames 1", &out), 0);
  EXPECT_NE(out.find(board.string() +
                     ": /display/format: unknown value \"RGB556\" (did you mean \"RGB565\"?)"),
            std::string::npos)
      << out;
  fs::remove(board);
}

// Without --fb the headless framebuffer is out/BOARD.fb under the working directory, the folder
// made when it is missing, and the summary says where.
TEST(Simulator, HeadlessWithoutFbMakesItsFolder) {
  const fs::path dir = temp("cwd");
  fs::create_directories(dir);
  const CommandResult r =
      run_command("cd " + dir.string() + " && " + SPECTRAST_SIM + " --board " + SPECTRAST_SOURCE +
                  "/boards/host-sim.json " + kScene + " --headless --frames 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "host-sim.fb"));
  EXPECT_NE(r.output.find("headless framebuffer out/host-sim.fb"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spectrast::test
