// llvmpipe on its own: the peer of the benchmark (bench/llvmpipe_peer.h) drawing a scene's frames
// back to back in this process and nothing else, as `spectrast render --repeat` draws spectrast's.
// bench/process_vs_process.py runs the two programs in turn on the same scene file.
//
//   llvmpipe_frames SCENE.json [--frames N] [--target srgb8|half] [--threads one|all] [--png F]
//     frames: timed frames after the warm-up (default 10)
//     target: SRGB8_ALPHA8 (GL encodes to sRGB as it stores; the default), or RGBA16F linear
//     threads: one, LP_NUM_THREADS=0 (llvmpipe draws on the calling thread; the default); all,
//     llvmpipe's own thread count
//     png: also writes the last frame as 8-bit sRGB (to compare with spectrast's --png)
//
// Prints "frame median: M ms (min A, max B, N frames)", as spectrast render does.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli_common.h"
#include "bench/llvmpipe_peer.h"
#include "bench/peer_scene.h"
#include "platform/png_writer.h"
#include "scene/scene.h"

namespace {

using namespace spectrast;

struct Options {
  std::string scene;
  int frames = 10;
  bench::PeerTarget target = bench::PeerTarget::kSrgb8;
  bool one_thread = true;
  std::string png;
};

[[noreturn]] void usage(const std::string& why) {
  throw std::runtime_error(why +
                           "\nusage: llvmpipe_frames SCENE.json [--frames N] [--target srgb8|half] "
                           "[--threads one|all] [--png FILE]");
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string value = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--frames" && !value.empty()) {
      o.frames = std::atoi(value.c_str());
      if (o.frames < 1) usage("--frames: expected a positive count, got " + value);
      ++i;
    } else if (a == "--target" && (value == "srgb8" || value == "half")) {
      o.target = value == "half" ? bench::PeerTarget::kLinearHalf : bench::PeerTarget::kSrgb8;
      ++i;
    } else if (a == "--threads" && (value == "one" || value == "all")) {
      o.one_thread = value == "one";
      ++i;
    } else if (a == "--png" && !value.empty()) {
      o.png = value;
      ++i;
    } else if (a.rfind("--", 0) != 0 && o.scene.empty()) {
      o.scene = a;
    } else {
      usage("unknown or incomplete argument " + a);
    }
  }
  if (o.scene.empty()) usage("a scene file is required");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    bench::use_peer_threads(o.one_thread);
    const auto lib = apps::load_library();
    const auto scene = scene::load_scene(o.scene, *lib);
    if (scene->objects.size() != 1) {
      throw std::runtime_error(o.scene + ": the peer draws scenes of one object");
    }
    const geometry::Mesh& mesh = scene->objects[0].mesh;
    bench::LlvmpipePeer peer;
    peer.set_mesh(o.scene, mesh.positions, mesh.normals, mesh.indices);
    peer.set_frame(bench::peer_frame(*scene, scene->image.width, scene->image.height, o.target));
    bench::warm_up(peer);
    std::vector<double> ms;
    for (int i = 0; i < o.frames; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      peer.render();
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    if (!o.png.empty()) {
      const std::string error = platform::write_png_rgb8(o.png, scene->image.width,
                                                         scene->image.height, peer.read_srgb8());
      if (!error.empty()) throw std::runtime_error(error);
    }
    std::printf("%s, %s, %s target: %dx%d, %u triangles\n", peer.renderer_name().c_str(),
                o.one_thread ? "LP_NUM_THREADS=0" : "default threads",
                o.target == bench::PeerTarget::kSrgb8 ? "SRGB8_ALPHA8" : "RGBA16F linear",
                scene->image.width, scene->image.height, unsigned(mesh.triangle_count()));
    std::printf("frame median: %.3f ms (min %.3f, max %.3f, %d frames)\n", ms[ms.size() / 2],
                ms.front(), ms.back(), o.frames);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "llvmpipe_frames: %s\n", e.what());
    return 1;
  }
}
