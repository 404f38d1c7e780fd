// The same frame from 1, 2, 3 and 7 threads is bit-identical: colour (which carries the
// interpolated barycentrics, depth and primitive of every sample) compared byte for byte.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/vertex_stage.h"
#include "tests/raster/harness.h"

namespace spectrast::test {
namespace {

struct Sample {
  float b0, b1, depth;
  uint32_t prim;
};

struct BaryShader {
  using Color = Sample;
  Color clear_color() const { return {0, 0, 1, 0xffffffffu}; }
  Color shade(const raster::Fragment& f) const { return {f.bary[0], f.bary[1], f.depth, f.prim}; }
  Color resolve(const Color* s, int n) const {
    Color r{0, 0, 0, s[0].prim};
    for (int i = 0; i < n; ++i) {
      r.b0 += s[i].b0;
      r.b1 += s[i].b1;
      r.depth += s[i].depth;
    }
    return r;
  }
};

struct FrameTarget {
  int32_t width;
  std::vector<Sample>* frame;
  void store(int32_t x, int32_t y, const Sample& s) { (*frame)[size_t(y) * width + x] = s; }
};

std::vector<Sample> render(unsigned threads, int samples, raster::DepthFormat depth) {
  raster::RasterConfig c;
  c.width = 333;
  c.height = 217;
  c.samples = samples;
  c.depth_format = depth;
  c.cull = raster::CullMode::kBack;
  c.max_vertices_per_submit = 1u << 16;
  c.max_triangles = 1u << 16;
  TestRasterizer r(c, threads);
  EXPECT_EQ(r.status(), raster::ConfigError::kOk);

  const geometry::Mesh sphere = geometry::uv_sphere_with_triangles(1.0f, 20000);
  geometry::Camera cam;
  std::vector<raster::ClipVertex> clip;
  const glm::mat4 mvp = cam.projection(float(c.width) / c.height) * cam.view() *
                        glm::rotate(glm::mat4(1), 0.7f, glm::vec3(0.3f, 1, 0.1f));
  geometry::to_clip(sphere.positions, mvp, clip);
  // Random overlapping window-space triangles on top, with depth ties among them.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(-50, 380), y(-50, 260), z(0, 1);
  std::vector<raster::WindowVertex> loose;
  std::vector<uint32_t> loose_idx;
  for (uint32_t i = 0; i < 3 * 400; ++i) {
    loose.push_back({x(rng), y(rng), i % 6 < 3 ? 0.25f : z(rng)});
    loose_idx.push_back(i);
  }
  r.rasterizer().begin_frame();
  r.rasterizer().submit_clip(clip.data(), uint32_t(clip.size()), sphere.indices.data(),
                             sphere.triangle_count(), 0);
  r.rasterizer().submit_window(loose.data(), uint32_t(loose.size()), loose_idx.data(), 400,
                               sphere.triangle_count());
  std::vector<Sample> frame(size_t(c.width) * c.height);
  FrameTarget target{c.width, &frame};
  r.render(BaryShader{}, target);
  EXPECT_GT(r.stats().setups, 5000u);
  return frame;
}

class Determinism : public ::testing::TestWithParam<std::tuple<int, raster::DepthFormat>> {};

TEST_P(Determinism, SameFrameFromOneTwoThreeAndSevenThreads) {
  const auto [samples, depth] = GetParam();
  const std::vector<Sample> one = render(1, samples, depth);
  size_t drawn = 0;
  for (const Sample& s : one) drawn += s.prim != 0xffffffffu;
  EXPECT_GT(drawn, one.size() / 4);
  for (unsigned threads : {2u, 3u, 7u}) {
    const std::vector<Sample> many = render(threads, samples, depth);
    ASSERT_EQ(std::memcmp(one.data(), many.data(), one.size() * sizeof(Sample)), 0)
        << threads << " threads differ from 1";
  }
}

INSTANTIATE_TEST_SUITE_P(Configs, Determinism,
                         ::testing::Combine(::testing::Values(1, 4),
                                            ::testing::Values(raster::DepthFormat::kUnorm16,
                                                              raster::DepthFormat::kFloat32)));

}  // namespace
}  // namespace spectrast::test
