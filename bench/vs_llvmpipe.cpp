// spectrast against Mesa's llvmpipe on the same frames, in one process, alternating frame by
// frame, with the ratio of median frame times and the CIEDE2000 between the two images.
//
//   vs_llvmpipe --threads one [--set goal|quick|full] [--rounds N] [--target srgb8|half]
//               [--order alternate|blocks] [--check-equal-image DE]
//   vs_llvmpipe --write-scenes DIR [--set ...]
//     one: llvmpipe with LP_NUM_THREADS=0 (draws on the calling thread), spectrast on 1 thread
//     all: llvmpipe's default thread count, spectrast on every core
//     srgb8: both frames end as 8-bit sRGB (spectrast renders RenderOptions::srgb8), the default;
//     half: llvmpipe into a linear half-float target, spectrast's linear frame
//     alternate: the two renderers' frames alternate (the default); blocks: all of one's, then
//     all of the other's (bench/peer_scene.h)
//     --write-scenes: writes each (mesh, size) of the set as DIR/<mesh>-<W>x<H>.json and prints
//     the paths, one a line, for the process-against-process run; renders nothing
//
// These are in-process figures; the comparison a user would make runs each renderer in its own
// process (bench/process_vs_process.py, in scripts/bench.sh), and docs/performance.md says what
// separates the two.
//
// Prints a Markdown table, one row per (mesh, resolution, spectrast variant): both medians,
// speedup = llvmpipe median / spectrast median (> 1: spectrast is faster), and the image
// difference (mean and largest CIEDE2000 over every pixel, sRGB8 against sRGB8). The last lines
// say where the goals stand. scripts/bench.sh runs both thread settings.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli_common.h"
#include "bench/llvmpipe_peer.h"
#include "bench/peer_scene.h"
#include "platform/atomic_file.h"

namespace {

using namespace spectrast;

struct Options {
  bool one_thread = true;
  std::string set = "goal";
  int rounds = 7;
  double equal_image_bound = -1;  // --check-equal-image: largest mean CIEDE2000 of a baked row
  bench::PeerTarget target = bench::PeerTarget::kSrgb8;
  bench::Order order = bench::Order::kAlternate;
  std::string scene_dir;  // --write-scenes
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--threads" && value != nullptr) {
      o.one_thread = std::strcmp(value, "one") == 0;
      if (!o.one_thread && std::strcmp(value, "all") != 0) {
        throw std::runtime_error("--threads: expected one or all, got " + std::string(value));
      }
      ++i;
    } else if (a == "--set" && value != nullptr) {
      o.set = value;
      ++i;
    } else if (a == "--rounds" && value != nullptr) {
      o.rounds = std::atoi(value);
      if (o.rounds < 1) throw std::runtime_error("--rounds: expected a positive count");
      ++i;
    } else if (a == "--target" && value != nullptr) {
      if (std::strcmp(value, "half") != 0 && std::strcmp(value, "srgb8") != 0) {
        throw std::runtime_error("--target: expected srgb8 or half, got " + std::string(value));
      }
      o.target = std::strcmp(value, "half") == 0 ? bench::PeerTarget::kLinearHalf
                                                 : bench::PeerTarget::kSrgb8;
      ++i;
    } else if (a == "--order" && value != nullptr) {
      if (std::strcmp(value, "alternate") != 0 && std::strcmp(value, "blocks") != 0) {
        throw std::runtime_error("--order: expected alternate or blocks, got " +
                                 std::string(value));
      }
      o.order =
          std::strcmp(value, "blocks") == 0 ? bench::Order::kBlocks : bench::Order::kAlternate;
      ++i;
    } else if (a == "--write-scenes" && value != nullptr) {
      o.scene_dir = value;
      ++i;
    } else if (a == "--check-equal-image" && value != nullptr) {
      o.equal_image_bound = std::atof(value);
      ++i;
    } else {
      throw std::runtime_error(
          "usage: vs_llvmpipe --threads one|all [--set goal|quick|full] [--rounds N] "
          "[--target srgb8|half] [--order alternate|blocks] [--check-equal-image MEAN_DE]; "
          "unknown argument " +
          a);
    }
  }
  return o;
}

// Each (mesh, size) once: the variants are the renderers' options, not the scene's.
void write_scenes(const std::vector<bench::PeerCase>& cases, const std::string& dir) {
  std::set<std::string> written;
  for (const bench::PeerCase& c : cases) {
    const std::string path = dir + "/" + c.mesh.name + "-" + std::to_string(c.width) + "x" +
                             std::to_string(c.height) + ".json";
    if (!written.insert(path).second) continue;
    const std::string text = bench::scene_json(c);
    const std::string error = platform::write_atomically(path, [&](const std::string& temp) {
      std::ofstream out(temp);
      out << text << "\n";
      return out.good() ? std::string() : temp + ": cannot write";
    });
    if (!error.empty()) throw std::runtime_error(error);
    std::printf("%s\n", path.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    bench::use_peer_threads(o.one_thread);
    const std::vector<bench::PeerCase> cases = bench::cases_of(o.set);
    if (!o.scene_dir.empty()) {
      write_scenes(cases, o.scene_dir);
      return 0;
    }
    const auto lib = apps::load_library();
    bench::LlvmpipePeer peer;
    std::printf(
        "peer: %s, %s, %s target; spectrast: %s%s; median of %d %s frames after "
        "warm-up, in one process\n\n",
        peer.renderer_name().c_str(), o.one_thread ? "LP_NUM_THREADS=0" : "default threads",
        o.target == bench::PeerTarget::kSrgb8 ? "SRGB8_ALPHA8" : "RGBA16F linear",
        o.one_thread ? "1 thread" : "every core",
        o.target == bench::PeerTarget::kSrgb8 ? ", 8-bit sRGB frame" : ", linear frame", o.rounds,
        o.order == bench::Order::kAlternate ? "alternating" : "back-to-back");
    std::printf(
        "| mesh | triangles | size | spectrast | spectrast ms | llvmpipe ms | speedup | "
        "CIEDE2000 mean | max |\n|---|---|---|---|---|---|---|---|---|\n");
    // The process's first measurement runs llvmpipe half again slower than every later one (its
    // first second: memory first-touched, buffers grown), however many frames it warms up: the
    // first case is measured once more, untimed, before the table.
    bench::measure(cases.front(), *lib, peer, o.one_thread ? 1 : 0, o.rounds, o.target, o.order);
    std::vector<bench::PeerResult> results;
    for (const bench::PeerCase& c : cases) {
      const bench::PeerResult r =
          bench::measure(c, *lib, peer, o.one_thread ? 1 : 0, o.rounds, o.target, o.order);
      results.push_back(r);
      std::printf("| %s | %u | %dx%d | %s | %.2f | %.2f | %.2f | %.3f | %.2f |\n",
                  c.mesh.name.c_str(), r.triangles, c.width, c.height, c.variant.name.c_str(),
                  r.spectrast_ms, r.peer_ms, r.peer_ms / r.spectrast_ms, r.delta_e_mean,
                  r.delta_e_max);
      std::fflush(stdout);
    }
    std::printf("\n");
    bench::print_goals(results);
    // Baked is the peer's own colour model (the same coefficients), so only rasterisation and
    // 8-bit rounding may separate the two images.
    int status = 0;
    for (const bench::PeerResult& r : results) {
      if (o.equal_image_bound >= 0 && r.what.variant.mode.mode == spectral::Mode::kBaked &&
          !(r.delta_e_mean <= o.equal_image_bound)) {
        std::fprintf(stderr,
                     "vs_llvmpipe: %s %s differs from llvmpipe by %.4f mean CIEDE2000 "
                     "(bound %.4f)\n",
                     r.what.mesh.name.c_str(), r.what.variant.name.c_str(), r.delta_e_mean,
                     o.equal_image_bound);
        status = 1;
      }
    }
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vs_llvmpipe: %s\n", e.what());
    return 1;
  }
}
