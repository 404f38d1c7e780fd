// How spectrast's frame time grows: against triangle count (1k to 1M, 1280x720), pixel count
// (320x240 to 1920x1080, 100k triangles), spectral bands (sampled:1 to 95, 100k triangles at
// 1280x720) and threads (1, 2). Baked float unless the row says otherwise; median of N frames
// after one warm-up, split into the renderer's stages (vertex, setup+binning, raster+shade).
// Each sweep ends with its log-log slope: time ~ size^slope, fitted by least squares.
//   scaling [--rounds N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "apps/cli_common.h"
#include "bench/peer_scene.h"

namespace {

using namespace spectrast;

struct Point {
  double size, ms;
};

struct Row {
  double total, vertex, setup, raster;
};

Row time_frames(const bench::PeerCase& c, const platform::SpectralLibrary& lib, unsigned threads,
                int rounds) {
  const bench::CaseRenderer r = bench::make_renderer(c, lib, threads);
  scene::Renderer& renderer = *r.renderer;
  scene::Frame frame;
  renderer.render(frame);
  std::vector<double> total, vertex, setup, raster;
  for (int i = 0; i < rounds; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(frame);
    total.push_back(apps::ms_since(t0));
    vertex.push_back(renderer.times().transform_ms);
    setup.push_back(renderer.times().setup_ms);
    raster.push_back(renderer.times().raster_ms);
  }
  return {bench::median(total), bench::median(vertex), bench::median(setup), bench::median(raster)};
}

// Least-squares slope of log(ms) against log(size).
double slope(const std::vector<Point>& p) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Point& q : p) {
    const double x = std::log(q.size), y = std::log(q.ms);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = double(p.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Least-squares line ms = fixed + per_unit * size: what each more triangle, pixel or band costs.
struct Affine {
  double fixed_ms, per_unit_ms;
};
Affine affine(const std::vector<Point>& p) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Point& q : p) sx += q.size, sy += q.ms, sxx += q.size * q.size, sxy += q.size * q.ms;
  const double n = double(p.size());
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - b * sx) / n, b};
}

void fits(const char* unit, const std::vector<Point>& p) {
  const Affine a = affine(p);
  const bool micro = a.per_unit_ms >= 1e-3;
  std::printf("\nslope (log-log) against %ss: %.2f; linear fit: %.2f ms + %.2f %s per %s\n", unit,
              slope(p), a.fixed_ms, a.per_unit_ms * (micro ? 1e3 : 1e6), micro ? "us" : "ns", unit);
}

void header(const char* what) {
  std::printf(
      "\n| %s | frame ms | vertex ms | setup+bin ms | raster+shade ms |\n"
      "|---|---|---|---|---|\n",
      what);
}

void row(const std::string& label, const Row& r) {
  std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", label.c_str(), r.total, r.vertex, r.setup,
              r.raster);
  std::fflush(stdout);
}

const bench::PeerVariant kBaked{"baked float", {spectral::Mode::kBaked, 0}, scene::Numeric::kFloat};

}  // namespace

int main(int argc, char** argv) {
  try {
    int rounds = 5;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
        rounds = std::atoi(argv[++i]);
      } else {
        throw std::runtime_error(std::string("usage: scaling [--rounds N]; unknown ") + argv[i]);
      }
    }
    if (rounds < 1) throw std::runtime_error("--rounds: expected a positive count");
    const auto lib = apps::load_library();
    const bench::PeerMesh sphere100k = bench::sphere_mesh(318);
    std::printf("spectrast frame time, median of %d frames, 1 thread unless said\n", rounds);
    // The process's first frames run slower than any later ones (memory first-touched): one
    // untimed sweep point first.
    time_frames({sphere100k, 1280, 720, kBaked}, *lib, 1, rounds);

    header("triangles (1280x720)");
    std::vector<Point> p;
    for (uint32_t segments : {32u, 100u, 318u, 1001u}) {
      const bench::PeerMesh m = bench::sphere_mesh(segments);
      const Row r = time_frames({m, 1280, 720, kBaked}, *lib, 1, rounds);
      row(m.name, r);
      p.push_back({2.0 * segments * (segments / 2 - 1), r.total});
    }
    fits("triangle", p);

    header("pixels (100k triangles)");
    p.clear();
    for (auto [w, h] : {std::pair{320, 240}, {640, 480}, {1280, 720}, {1920, 1080}}) {
      const Row r = time_frames({sphere100k, w, h, kBaked}, *lib, 1, rounds);
      row(std::to_string(w) + "x" + std::to_string(h), r);
      p.push_back({double(w) * h, r.total});
    }
    fits("pixel", p);

    header("bands (sampled:N float, 100k triangles, 1280x720)");
    p.clear();
    for (uint32_t bands : {1u, 4u, 16u, 32u, 64u, 95u}) {
      const bench::PeerVariant v{
          "sampled", {spectral::Mode::kSampled, bands}, scene::Numeric::kFloat};
      const Row r = time_frames({sphere100k, 1280, 720, v}, *lib, 1, rounds);
      row("sampled:" + std::to_string(bands), r);
      p.push_back({double(bands), r.total});
    }
    fits("band", p);

    header("threads (100k triangles, 1280x720)");
    double one = 0;
    for (unsigned threads : {1u, 2u}) {
      const Row r = time_frames({sphere100k, 1280, 720, kBaked}, *lib, threads, rounds);
      row(std::to_string(threads), r);
      if (threads == 1) one = r.total;
      if (threads == 2) std::printf("\nspeedup on 2 threads: %.2fx\n", one / r.total);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scaling: %s\n", e.what());
    return 1;
  }
}
