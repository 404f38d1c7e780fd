// spectrast-sim: the firmware frame loop on a desktop, against a simulated board: an SDL2 window
// (or, headless, a file-backed memory-mapped framebuffer in the board's exact pixel format) and
// GPIO lines recorded as a Value Change Dump. With --firmware the frame is the firmware
// component's (runtime/), the same bits as the boards and the MPS2 images show; without, the
// host renderer's.
//   spectrast-sim --board boards/host-sim.json SCENE.json|PACK.spak [--firmware [--still]
//                 [--hashes]] [--frames N] [--headless] [--snapshot OUT.png] [--vcd OUT.vcd]
//                 [--orbit] [--fb PATH]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/geometric.hpp>

#include "apps/cli_common.h"
#include "apps/command_line.h"
#include "boards/board_io.h"
#include "boards/board_profile.h"
#include "boards/firmware_loop.h"
#include "boards/runtime_display.h"
#include "platform/png_writer.h"
#include "platform/vcd.h"
#include "spectrast_version.h"
#include "tools/asset_packer.h"

namespace {

using namespace spectrast;

struct SimArgs {
  std::string board, scene, snapshot, vcd, fb, spectral, numeric = "float", light_spectrum;
  int frames = 10;
  bool headless = false, orbit = false, quiet = false, firmware = false, still = false,
       hashes = false;
  unsigned threads = 0;
};

// The top-left part of the frame when sizes differ, in the display's layout and stride.
void pack_frame(const scene::Frame& f, platform::Display& d) {
  const platform::DisplayGeometry& g = d.geometry();
  const int bpp = g.layout.bytes_per_pixel();
  const int32_t w = std::min(f.width, g.width), h = std::min(f.height, g.height);
  for (int32_t y = 0; y < h; ++y) {
    uint8_t* row = d.pixels() + size_t(y) * g.stride;
    for (int32_t x = 0; x < w; ++x) {
      platform::pack_pixel(g.layout, x, y, &f.rgb[3 * (size_t(y) * f.width + x)],
                           row + size_t(x) * bpp);
    }
  }
}

// What the display shows, as 8-bit RGB (for --snapshot).
std::vector<uint8_t> unpack(const platform::DisplayGeometry& g, const uint8_t* pixels) {
  std::vector<uint8_t> rgb(size_t(g.width) * g.height * 3);
  const int bpp = g.layout.bytes_per_pixel();
  for (int32_t y = 0; y < g.height; ++y) {
    for (int32_t x = 0; x < g.width; ++x) {
      platform::unpack_pixel_rgb8(g.layout, pixels + size_t(y) * g.stride + size_t(x) * bpp,
                                  &rgb[3 * (size_t(y) * g.width + x)]);
    }
  }
  return rgb;
}

bool is_pack_file(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".spak") == 0;
}

// What a frame does: the host renderer's frame packed into the display, or the firmware
// component's strips copied into it.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual boards::FrameWork work(int frame, platform::Display& display) = 0;
  virtual std::string describe() const = 0;
};

class HostFrames : public FrameSource {
 public:
  HostFrames(const SimArgs& a, const boards::BoardProfile& board)
      : orbit_(a.orbit), frames_(a.frames) {
    if (is_pack_file(a.scene))
      throw scene::SceneError(a.scene +
                              ": an asset pack is drawn by the firmware component: add --firmware");
    const auto lib = apps::load_library();
    scene_ = apps::load_scene(a.scene, *lib);
    scene::RenderOptions o;
    o.width = board.display.width;
    o.height = board.display.height;
    o.threads = a.threads;
    if (!a.spectral.empty()) o.mode = apps::parse_mode(a.spectral);
    o.numeric = apps::parse_numeric(a.numeric);
    numeric_ = a.numeric;
    renderer_ = std::make_unique<scene::Renderer>(*scene_, o);
  }
  boards::FrameWork work(int i, platform::Display&) override {
    if (orbit_) {
      const glm::vec3 target = scene_->camera.target, offset = scene_->camera.eye - target;
      const float angle = float(2 * std::numbers::pi * i / std::max(frames_, 1));
      const glm::vec3 e{offset.x * std::cos(angle) + offset.z * std::sin(angle), offset.y,
                        -offset.x * std::sin(angle) + offset.z * std::cos(angle)};
      renderer_->set_eye(target + e);
    }
    return {[this] { renderer_->render(frame_); },
            [this](platform::Display& d) { pack_frame(frame_, d); }};
  }
  std::string describe() const override {
    return "host renderer, " + apps::mode_name(renderer_->mode()) + ", " + numeric_;
  }

 private:
  bool orbit_;
  int frames_;
  std::string numeric_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<scene::Renderer> renderer_;
  scene::Frame frame_;
};

// The firmware component: a pack file, or the scene packed here as tools/pack_assets would, drawn
// at the display's size; frame i of the scene's animation (runtime/animation.h), as the boards
// play it, or its first frame held (--still).
class FirmwareFrames : public FrameSource {
 public:
  FirmwareFrames(const SimArgs& a, const boards::BoardProfile& board)
      : still_(a.still), hashes_(a.hashes) {
    if (a.orbit)
      throw scene::SceneError(
          "--orbit moves the host renderer's camera; the firmware component plays the scene's "
          "\"animation\" (its \"orbit_turns\")");
    std::string e;
    const auto lib = apps::load_library();
    if (is_pack_file(a.scene)) {
      e = boards::open_pack_file(a.scene, &storage_, &pack_);
    } else {
      const auto scene = apps::load_scene(a.scene, *lib);
      tools::PackOptions o;
      o.spectra = !a.light_spectrum.empty();
      e = boards::open_pack(a.scene, tools::build_pack(*scene, o), &storage_, &pack_);
    }
    if (e.empty()) e = display_.init(pack_, board.display);
    if (e.empty() && !a.light_spectrum.empty()) e = replace_light_spectrum(a, *lib);
    if (!e.empty()) throw scene::SceneError(e);
  }
  boards::FrameWork work(int i, platform::Display& d) override {
    return {[this, i, &d] {
              uint64_t hash = 0;
              const runtime::FrameResult r =
                  display_.render_animation(still_ ? 0 : uint32_t(i), d.pixels(), &hash);
              if (r.status != runtime::FrameStatus::kOk)
                throw scene::SceneError("frame " + std::to_string(i) + ": " +
                                        runtime::to_string(r.status));
              if (hashes_) std::printf("frame %d hash %016llx ok\n", i, (unsigned long long)hash);
            },
            [](platform::Display&) {}};  // the strips went into the display as they finished
  }
  // --light-spectrum: light 0 re-baked by the component (Renderer::set_light_spectrum) with a
  // library spectrum or "blackbody:K", sampled at the pack's spectral samples.
  std::string replace_light_spectrum(const SimArgs& a, const platform::SpectralLibrary& lib) {
    if (!pack_.has_spectra())
      return a.scene + ": the pack holds no spectra to re-bake with (pack it with --spectra)";
    spectral::Spectrum s = spectral::Spectrum::constant(0);
    const std::string& name = a.light_spectrum;
    if (name.rfind("blackbody:", 0) == 0) {
      const double k = std::atof(name.c_str() + 10);
      if (!(k >= 100 && k <= 1e6)) return "--light-spectrum " + name + ": expected 100 to 1e6 K";
      s = spectral::Spectrum::blackbody(k);
    } else if (const platform::TabulatedSpectrum* t = lib.find(name)) {
      s = spectral::Spectrum::table(t->view());
    } else {
      return "--light-spectrum: unknown spectrum \"" + name +
             "\" (a library name such as CIE-A, or blackbody:K)";
    }
    std::vector<float> values;
    for (uint32_t i = 0; i < pack_.spectra().sample_count; ++i)
      values.push_back(float(s.at(pack_.spectral_samples()[i].nm)));
    const runtime::BakeError b =
        display_.set_light_spectrum(0, values.data(), uint32_t(values.size()));
    return b == runtime::BakeError::kOk ? ""
                                        : "--light-spectrum " + name + ": " + runtime::to_string(b);
  }

  std::string describe() const override {
    return std::string("firmware component, ") +
           (display_.repacks() ? "repacked into the display's layout" : "the display's format");
  }

 private:
  bool still_, hashes_;
  std::vector<uint64_t> storage_;
  runtime::AssetPack pack_;
  boards::RuntimeDisplay display_;
};

int simulate(const SimArgs& a) {
  const boards::BoardProfile board = boards::load_board(a.board);
  std::unique_ptr<FrameSource> source;
  if (a.firmware) {
    source = std::make_unique<FirmwareFrames>(a, board);
  } else {
    source = std::make_unique<HostFrames>(a, board);
  }

  std::string error, why_headless = a.headless ? "--headless" : "";
  boards::BoardDevices dev;
  if (!a.headless) {
    dev.display = platform::open_sdl_display(board.display, "spectrast-sim: " + board.name, &error);
    if (!dev.display) why_headless = error;
  }
  const std::string fb = a.fb.empty() ? "out/" + board.name + ".fb" : a.fb;
  if (!dev.display && a.fb.empty()) {  // the default's folder is ours to make
    std::error_code ec;
    std::filesystem::create_directories("out", ec);
    if (ec)
      throw scene::SceneError("cannot create out/ for the headless framebuffer " + fb + " (" +
                              ec.message() + "): give --fb PATH");
  }
  if (!dev.display) {
    dev.display = platform::open_mapped_display(fb, board.display, true, &error);
    if (!dev.display) throw scene::SceneError(error);
  }
  platform::VcdRecorder vcd(!a.vcd.empty());
  if (std::string e = boards::open_board_lines(board, vcd, &dev); !e.empty())
    throw scene::SceneError(e);
  const boards::BoardIo io = dev.io(board.te_timeout_ms);
  platform::Display* display = dev.display.get();

  // Sized (and touched) before the first frame, so a long run's memory stays flat.
  std::vector<double> totals(size_t(a.frames)), renders(size_t(a.frames));
  int te_timeouts = 0, frames = 0;
  for (; frames < a.frames; ++frames) {
    boards::FrameTiming t;
    if (std::string e = boards::run_frame(source->work(frames, *display), io, &t); !e.empty()) {
      if (e == "window closed") break;
      throw scene::SceneError(e);
    }
    totals[size_t(frames)] = t.total_ms;
    renders[size_t(frames)] = t.render_ms;
    te_timeouts += t.te_timed_out;
  }
  totals.resize(size_t(frames));
  renders.resize(size_t(frames));
  if (!a.vcd.empty()) {
    if (std::string e = vcd.write(a.vcd); !e.empty()) throw scene::SceneError(e);
  }
  if (!a.snapshot.empty()) {
    const auto rgb = unpack(board.display, display->pixels());
    if (std::string e =
            platform::write_png_rgb8(a.snapshot, board.display.width, board.display.height, rgb);
        !e.empty()) {
      throw scene::SceneError(e);
    }
  }
  if (!a.quiet && !totals.empty()) {
    auto stats = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return std::vector<double>{v.front(), v[v.size() / 2], v.back()};
    };
    const auto s = stats(totals), r = stats(renders);
    std::printf("spectrast-sim: board %s, %dx%d %s (stride %d), %s, %zu frames, %s\n",
                board.name.c_str(), board.display.width, board.display.height,
                platform::describe(board.display.layout).c_str(), board.display.stride,
                why_headless.empty() ? "SDL2 window" : ("headless framebuffer " + fb).c_str(),
                totals.size(), source->describe().c_str());
    if (!why_headless.empty() && !a.headless)
      std::printf("  headless because: %s\n", why_headless.c_str());
    std::printf("  frame time min %.2f ms, median %.2f ms, max %.2f ms (render median %.2f ms)\n",
                s[0], s[1], s[2], r[1]);
    // A board's own rate is its core's instructions per frame at its clock (docs/firmware.md),
    // not this host's.
    std::printf(
        "  this host's rate: %.1f fps (the board's target %.1f fps is measured on the board)%s\n",
        1000.0 / s[1], board.fps,
        te_timeouts ? (", " + std::to_string(te_timeouts) + " tearing-effect timeouts").c_str()
                    : "");
    if (!a.vcd.empty())
      std::printf("  GPIO: %zu line changes in %s\n", vcd.change_count(), a.vcd.c_str());
    if (!a.snapshot.empty()) std::printf("  snapshot: %s\n", a.snapshot.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"spectrast-sim: the firmware frame loop against a simulated board"};
  app.set_version_flag("--version", std::string("spectrast-sim ") + SPECTRAST_VERSION + " (" +
                                        SPECTRAST_REVISION + ")");
  SimArgs a;
  app.add_option("--board", a.board, "Board profile (boards/NAME.json)")->required();
  app.add_option("scene", a.scene, "Scene file")->required();
  app.add_option("--frames", a.frames, "Frames to run")->check(CLI::Range(1, 1000000));
  app.add_flag("--headless", a.headless, "No window: a file-backed memory-mapped framebuffer");
  app.add_option("--fb", a.fb,
                 "The headless framebuffer file (default out/BOARD.fb, out/ made when missing)");
  app.add_option("--snapshot", a.snapshot, "Save what the display shows as PNG");
  app.add_option("--vcd", a.vcd, "Write every GPIO change as a Value Change Dump");
  app.add_flag("--orbit", a.orbit, "Move the camera around its target, one turn over the frames");
  app.add_flag("--firmware", a.firmware,
               "Draw with the firmware component (runtime/): the scene packed here, or a .spak "
               "pack, in the boards' bits, playing the scene's animation");
  app.add_flag("--still", a.still,
               "With --firmware: hold the first frame of the scene's animation");
  app.add_flag("--hashes", a.hashes,
               "With --firmware: print each frame's hash, as runtime_sequence and the MPS2 "
               "images do");
  app.add_option("--light-spectrum", a.light_spectrum,
                 "With --firmware: light 0's spectrum replaced on the device (a library name such "
                 "as CIE-A, or blackbody:K), re-baked by the firmware component");
  app.add_option("--spectral", a.spectral, "reference | baked | sampled:N");
  app.add_option("--numeric", a.numeric,
                 "float | fixed | fixed-mcu (32-bit high-word "
                 "products, baked)")
      ->check(CLI::IsMember({"float", "fixed", "fixed-mcu"}));
  app.add_option("--threads", a.threads, "Worker threads (0: every core)");
  app.add_flag("--quiet", a.quiet, "Print nothing but errors");
  if (const auto code = apps::parse_command_line(app, argc, argv)) return *code;
  try {
    return simulate(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectrast-sim: %s\n", e.what());
    return 1;
  }
}
