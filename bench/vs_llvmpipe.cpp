// spectrast against Mesa's llvmpipe on the same frames, in one process, alternating frame by
// frame, with the ratio of median frame times and the CIEDE2000 between the two images.
//
//   vs_llvmpipe --threads one [--set goal|quick|full] [--rounds N] [--check-equal-image DE]
//     one: llvmpipe with LP_NUM_THREADS=0 (draws on the calling thread), spectrast on 1 thread
//     all: llvmpipe's default thread count, spectrast on every core
//
// Prints a Markdown table, one row per (mesh, resolution, spectrast variant): both medians,
// speedup = llvmpipe median / spectrast median (> 1: spectrast is faster), and the image
// difference (mean and largest CIEDE2000 over every pixel, sRGB8 against sRGB8). The last lines
// say where the goals stand. scripts/bench.sh runs both thread settings.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "apps/cli_common.h"
#include "bench/llvmpipe_peer.h"
#include "bench/peer_scene.h"

namespace {

using namespace spectrast;

struct Options {
  bool one_thread = true;
  std::string set = "goal";
  int rounds = 7;
  double equal_image_bound = -1;  // --check-equal-image: largest mean CIEDE2000 of a baked row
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
    } else if (a == "--check-equal-image" && value != nullptr) {
      o.equal_image_bound = std::atof(value);
      ++i;
    } else {
      throw std::runtime_error(
          "usage: vs_llvmpipe --threads one|all [--set goal|quick|full] "
          "[--rounds N] [--check-equal-image MEAN_DE]; unknown argument " +
          a);
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    // llvmpipe reads its thread count when the first context is created.
    if (o.one_thread) {
      setenv("LP_NUM_THREADS", "0", 1);
    } else {
      unsetenv("LP_NUM_THREADS");
    }
    const auto lib = apps::load_library();
    bench::LlvmpipePeer peer;
    const std::vector<bench::PeerCase> cases = bench::cases_of(o.set);
    std::printf("peer: %s, %s; spectrast: %s; median of %d alternating frames after warm-up\n\n",
                peer.renderer_name().c_str(), o.one_thread ? "LP_NUM_THREADS=0" : "default threads",
                o.one_thread ? "1 thread" : "every core", o.rounds);
    std::printf(
        "| mesh | triangles | size | spectrast | spectrast ms | llvmpipe ms | speedup | "
        "CIEDE2000 mean | max |\n|---|---|---|---|---|---|---|---|---|\n");
    // The process's first measurement runs llvmpipe half again slower than every later one (its
    // first second: memory first-touched, buffers grown), however many frames it warms up: the
    // first case is measured once more, untimed, before the table.
    bench::measure(cases.front(), *lib, peer, o.one_thread ? 1 : 0, o.rounds);
    std::vector<bench::PeerResult> results;
    for (const bench::PeerCase& c : cases) {
      const bench::PeerResult r = bench::measure(c, *lib, peer, o.one_thread ? 1 : 0, o.rounds);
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
