// spectrast-board: the firmware on a Linux board (or the virtual one under QEMU). Draws with the
// firmware component (runtime/) the animation of the asset pack linked into the image (the
// sequence's scene, boards/firmware/sequence.h) or of one given with --pack, at the display's
// size, each strip copied into the board's display (/dev/fbN or a mapped region) as it finishes,
// while driving its frame-start and frame-done lines (libgpiod), waiting on the tearing-effect
// input when the profile has one. --still holds the animation's first frame; --baked draws the
// older image instead: one picture baked into it at build time.
//   spectrast-board BOARD.json [--pack PACK.spak] [--still] [--baked] [--frames N]
//                   [--vcd OUT.vcd] [--check-gpio-errors]
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "boards/board_io.h"
#include "boards/firmware/firmware_scene.h"
#include "boards/firmware/render_frame.h"
#include "boards/runtime_display.h"
#include "platform/gpiod_lines.h"
#include "scene/scene_error.h"
#include "spectrast_version.h"

extern const uint8_t kSequencePack[];
extern const uint32_t kSequencePack_bytes;

namespace {

using namespace spectrast;

struct Args {
  std::string board, vcd, pack;
  int frames = 3;
  bool check_gpio_errors = false, baked = false, still = false;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "spectrast-board: %s\nusage: spectrast-board BOARD.json [--pack PACK.spak] "
               "[--still] [--baked] [--frames N] [--vcd OUT.vcd] [--check-gpio-errors]\n",
               why);
  return 2;
}

// Asks libgpiod for what cannot be had and prints each refusal: a line already held (by this
// program, as frame_done), a missing chip, an offset past the chip's end, an unknown name.
int check_gpio_errors(const boards::BoardProfile& b, platform::GpioOutput* held) {
  std::string error;
  int refused = 0;
  auto expect_refusal = [&](const char* what, bool opened) {
    std::printf("GPIO-CHECK %s: %s\n", what, opened ? "OPENED (expected an error)" : error.c_str());
    refused += !opened;
    error.clear();
  };
  expect_refusal("busy", platform::open_gpiod_output(b.frame_done, "second_frame_done",
                                                     "spectrast-check", &error) != nullptr);
  expect_refusal("missing-chip", platform::open_gpiod_output({"gpiochip99", 0, ""}, "frame_done",
                                                             "spectrast-check", &error) != nullptr);
  platform::GpioLineRef past = b.frame_done;
  past.offset = 1000;
  past.name.clear();
  expect_refusal("offset", platform::open_gpiod_output(past, "frame_done", "spectrast-check",
                                                       &error) != nullptr);
  expect_refusal("name", platform::open_gpiod_output({"", -1, "NO_SUCH_LINE"}, "frame_done",
                                                     "spectrast-check", &error) != nullptr);
  std::printf("GPIO-CHECK %d of 4 refused (holder %s)\n", refused, held->name().c_str());
  return refused == 4 ? 0 : 1;
}

// What a frame draws, and its hash once drawn.
class Frames {
 public:
  virtual ~Frames() = default;
  virtual std::function<void()> render(int frame) = 0;
  virtual uint64_t hash() const = 0;
  virtual bool ok() const = 0;
};

// The firmware component: frame i of the pack's animation (its first, held, with --still).
class RuntimeFrames : public Frames {
 public:
  std::string init(const Args& a, platform::Display& display, int32_t width, int32_t height) {
    std::string e = a.pack.empty()
                        ? boards::open_pack("the linked pack",
                                            {kSequencePack, kSequencePack + kSequencePack_bytes},
                                            &storage_, &pack_)
                        : boards::open_pack_file(a.pack, &storage_, &pack_);
    if (!e.empty()) return e;
    platform::DisplayGeometry g = display.geometry();
    g.width = width, g.height = height;
    display_ = &display;
    still_ = a.still;
    return renderer_.init(pack_, g);
  }
  std::function<void()> render(int i) override {
    return [this, i] {
      result_ = renderer_.render_animation(still_ ? 0 : uint32_t(i), display_->pixels(), &hash_);
    };
  }
  uint64_t hash() const override { return hash_; }
  bool ok() const override { return result_.status == runtime::FrameStatus::kOk; }

 private:
  std::vector<uint64_t> storage_;
  runtime::AssetPack pack_;
  boards::RuntimeDisplay renderer_;
  platform::Display* display_ = nullptr;
  bool still_ = false;
  runtime::FrameResult result_;
  uint64_t hash_ = 0;
};

// The baked image's one picture, packed as each tile resolves.
class BakedFrames : public Frames {
 public:
  explicit BakedFrames(platform::Display& d) : display_(d) {}
  std::function<void()> render(int) override {
    return [this] {
      const platform::DisplayGeometry& g = display_.geometry();
      result_ = firmware::render_frame({display_.pixels(), g.stride, g.layout});
    };
  }
  uint64_t hash() const override { return result_.hash; }
  bool ok() const override { return result_.ok; }

 private:
  platform::Display& display_;
  firmware::FrameResult result_{};
};

int run(const Args& a) {
  const boards::BoardProfile board = boards::load_board(a.board);
  const firmware::SceneInfo& s = firmware::kScene;
  if (a.baked && (board.display.width != s.width || board.display.height != s.height)) {
    std::fprintf(stderr,
                 "spectrast-board: %s: /display is %dx%d but the baked image renders %dx%d (set "
                 "SPECTRAST_FIRMWARE_SIZE to the board's size and rebuild)\n",
                 board.path.c_str(), board.display.width, board.display.height, s.width, s.height);
    return 1;
  }
  platform::VcdRecorder vcd(!a.vcd.empty());
  boards::BoardDevices dev;
  if (std::string e = boards::open_board_devices(board, vcd, "out/" + board.name + ".fb", &dev);
      !e.empty()) {
    std::fprintf(stderr, "spectrast-board: %s\n", e.c_str());
    return 1;
  }
  const platform::DisplayGeometry& g = dev.display->geometry();
  const int32_t width = board.display.width, height = board.display.height;
  if (g.width < width || g.height < height) {
    std::fprintf(stderr, "spectrast-board: the display is %dx%d, smaller than the %dx%d frame\n",
                 g.width, g.height, width, height);
    return 1;
  }
  std::unique_ptr<Frames> frames;
  if (a.baked) {
    frames = std::make_unique<BakedFrames>(*dev.display);
  } else {
    auto r = std::make_unique<RuntimeFrames>();
    if (std::string e = r->init(a, *dev.display, width, height); !e.empty()) {
      std::fprintf(stderr, "spectrast-board: %s\n", e.c_str());
      return 1;
    }
    frames = std::move(r);
  }
  std::printf("spectrast-board: %s, display %s, %s\n", board.name.c_str(),
              dev.display->describe().c_str(),
              a.baked ? "the baked image" : "the firmware component");
  // For a host that checks the screen: the layout as numbers.
  std::printf("FB-LAYOUT %d %d %d %d %d %d %d %d %d\n", g.width, g.height, g.layout.bits_per_pixel,
              g.layout.red.offset, g.layout.red.length, g.layout.green.offset,
              g.layout.green.length, g.layout.blue.offset, g.layout.blue.length);
  int status = 0;
  if (a.check_gpio_errors) status = check_gpio_errors(board, dev.frame_done.get());

  const boards::BoardIo io = dev.io(board.te_timeout_ms);
  int te_timeouts = 0;
  for (int i = 0; i < a.frames; ++i) {
    // The firmware packs into the display as it goes: nothing to pack after.
    const boards::FrameWork work{frames->render(i), [](platform::Display&) {}};
    boards::FrameTiming t;
    if (std::string e = boards::run_frame(work, io, &t); !e.empty()) {
      std::fprintf(stderr, "spectrast-board: frame %d: %s\n", i, e.c_str());
      return 1;
    }
    std::printf("FRAME %d %dx%d hash %016llx render %.1f ms total %.1f ms%s%s\n", i, width, height,
                static_cast<unsigned long long>(frames->hash()), t.render_ms, t.total_ms,
                frames->ok() ? "" : " INCOMPLETE", t.te_timed_out ? " te-timeout" : "");
    if (!frames->ok()) status = 1;
    te_timeouts += t.te_timed_out ? 1 : 0;
  }
  std::printf("spectrast-board: after %d frames: %s\n", a.frames, dev.display->describe().c_str());
  if (dev.tearing_effect != nullptr) {
    std::printf(
        "spectrast-board: the tearing-effect input timed out on %d of %d frames (each presented "
        "after its %d ms timeout)\n",
        te_timeouts, a.frames, board.te_timeout_ms);
  }
  if (!a.vcd.empty()) {
    if (std::string e = vcd.write(a.vcd); !e.empty()) {
      std::fprintf(stderr, "spectrast-board: %s\n", e.c_str());
      return 1;
    }
  }
  std::fflush(stdout);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--version") {
      std::printf("spectrast-board %s (%s)\n", SPECTRAST_VERSION, SPECTRAST_REVISION);
      return 0;
    }
    if (arg == "--frames" && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 1 || n > 1000000) return usage("--frames takes 1 to 1000000");
      a.frames = int(n);
    } else if (arg == "--vcd" && i + 1 < argc) {
      a.vcd = argv[++i];
    } else if (arg == "--pack" && i + 1 < argc) {
      a.pack = argv[++i];
    } else if (arg == "--check-gpio-errors") {
      a.check_gpio_errors = true;
    } else if (arg == "--baked") {
      a.baked = true;
    } else if (arg == "--still") {
      a.still = true;
    } else if (!arg.empty() && arg[0] != '-' && a.board.empty()) {
      a.board = arg;
    } else {
      return usage(("unexpected argument " + arg).c_str());
    }
  }
  if (a.board.empty()) return usage("a board profile is required");
  try {
    return run(a);
  } catch (const scene::SceneError& e) {  // a profile that cannot be used: bad input
    std::fprintf(stderr, "spectrast-board: %s\n", e.what());
    return 1;
  }
}
