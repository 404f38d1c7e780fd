// Rasterizer throughput: triangle setup rate, fill rate of a full-screen quad at 1280x720, and a
// 100k-triangle sphere at 1280x720 with depth test, on 1 and 2 threads.
//   ./build/bench/bench_raster            (counters: Mtri/s, Mpix/s)
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/vertex_stage.h"
#include "platform/parallel_render.h"
#include "raster/rasterizer.h"

namespace {

using namespace spectrast;

struct Rgb {
  float r, g, b;
};

// Interpolates a per-vertex normal and shades it with one directional light: the shape of the
// work a real material does per pixel, without the spectral part.
struct NormalShader {
  using Color = Rgb;
  const std::vector<glm::vec3>* normals;
  const std::vector<uint32_t>* indices;
  Color clear_color() const { return {0, 0, 0}; }
  Color shade(const raster::Fragment& f) const {
    const uint32_t* v = &(*indices)[3 * f.prim];
    const glm::vec3 n =
        f.bary[0] * (*normals)[v[0]] + f.bary[1] * (*normals)[v[1]] + f.bary[2] * (*normals)[v[2]];
    const float c = glm::max(glm::dot(n, glm::vec3(0.3f, 0.5f, 0.8f)), 0.0f);
    return {c, c, c};
  }
  Color resolve(const Color* s, int n) const {
    Rgb sum{0, 0, 0};
    for (int i = 0; i < n; ++i) sum = {sum.r + s[i].r, sum.g + s[i].g, sum.b + s[i].b};
    return {sum.r / n, sum.g / n, sum.b / n};
  }
};

struct FrameTarget {
  int32_t width;
  std::vector<Rgb>* frame;
  void store(int32_t x, int32_t y, const Rgb& c) { (*frame)[size_t(y) * width + x] = c; }
};

raster::RasterConfig hd_config() {
  raster::RasterConfig c;
  c.width = 1280;
  c.height = 720;
  c.cull = raster::CullMode::kBack;
  c.max_vertices_per_submit = 1u << 20;
  c.max_triangles = 1u << 20;
  c.bin_chunks = 1u << 17;
  return c;
}

class Frame {
 public:
  Frame(const raster::RasterConfig& c, unsigned threads)
      : arena_(raster::Rasterizer::arena_bytes(c)),
        pool_(threads),
        ws_(c, pool_.size()),
        pixels_(size_t(c.width) * c.height) {
    r_.init(c, arena_.data(), arena_.size());
  }
  raster::Rasterizer& rasterizer() { return r_; }
  void render(const NormalShader& shader) {
    FrameTarget t{r_.config().width, &pixels_};
    platform::render_frame(r_, pool_, ws_, shader, t);
  }

 private:
  std::vector<unsigned char> arena_;
  raster::Rasterizer r_;
  platform::ThreadPool pool_;
  platform::TileWorkspaces<Rgb> ws_;
  std::vector<Rgb> pixels_;
};

void BM_TriangleSetup(benchmark::State& state) {
  raster::RasterConfig c = hd_config();
  c.cull = raster::CullMode::kNone;
  Frame f(c, 1);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> x(0, 1280), y(0, 720), d(-8, 8);
  std::vector<raster::WindowVertex> v;
  std::vector<uint32_t> idx;
  constexpr uint32_t kTriangles = 100000;
  for (uint32_t t = 0; t < kTriangles; ++t) {
    const float cx = x(rng), cy = y(rng);
    for (int i = 0; i < 3; ++i) {
      idx.push_back(uint32_t(v.size()));
      v.push_back({cx + d(rng), cy + d(rng), 0.5f});
    }
  }
  for (auto _ : state) {
    f.rasterizer().begin_frame();
    f.rasterizer().submit_window(v.data(), uint32_t(v.size()), idx.data(), kTriangles, 0);
    benchmark::DoNotOptimize(f.rasterizer().stats().setups);
  }
  state.counters["Mtri/s"] = benchmark::Counter(double(kTriangles) * state.iterations() / 1e6,
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TriangleSetup)->Unit(benchmark::kMillisecond);

void BM_FillFullScreenQuad(benchmark::State& state) {
  const raster::RasterConfig c = hd_config();
  Frame f(c, unsigned(state.range(0)));
  const std::vector<raster::WindowVertex> v = {
      {0, 0, 0.5f}, {1280, 0, 0.5f}, {1280, 720, 0.5f}, {0, 720, 0.5f}};
  const std::vector<uint32_t> idx = {0, 3, 2, 0, 2, 1};
  const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
  const NormalShader shader{&normals, &idx};
  for (auto _ : state) {
    f.rasterizer().begin_frame();
    f.rasterizer().submit_window(v.data(), 4, idx.data(), 2, 0);
    f.render(shader);
  }
  state.counters["Mpix/s"] =
      benchmark::Counter(1280.0 * 720 * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FillFullScreenQuad)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Sphere100k(benchmark::State& state) {
  const raster::RasterConfig c = hd_config();
  Frame f(c, unsigned(state.range(0)));
  const geometry::Mesh sphere = geometry::uv_sphere_with_triangles(1.0f, 100000);
  geometry::Camera cam;
  cam.eye = {0, 0, 3.2f};
  std::vector<raster::ClipVertex> clip;
  geometry::to_clip(sphere.positions, cam.projection(1280.0f / 720) * cam.view(), clip);
  const NormalShader shader{&sphere.normals, &sphere.indices};
  for (auto _ : state) {
    f.rasterizer().begin_frame();
    f.rasterizer().submit_clip(clip.data(), uint32_t(clip.size()), sphere.indices.data(),
                               sphere.triangle_count(), 0);
    f.render(shader);
  }
  state.counters["Mtri/s"] = benchmark::Counter(
      double(sphere.triangle_count()) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
  state.counters["triangles"] = sphere.triangle_count();
}
BENCHMARK(BM_Sphere100k)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
