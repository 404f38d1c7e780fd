// Perspective-correct interpolation: a plane seen at a steep angle, its world position rebuilt
// from the interpolated barycentrics, against the analytic ray-plane intersection through each
// pixel centre.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/vertex_stage.h"
#include "tests/raster/harness.h"

namespace spectrast::test {
namespace {

struct WorldPos {
  float x, y, z;
  bool hit;
};

struct PositionShader {
  using Color = WorldPos;
  const std::vector<glm::vec3>* positions;
  const std::vector<uint32_t>* indices;
  Color clear_color() const { return {0, 0, 0, false}; }
  Color shade(const raster::Fragment& f) const {
    const uint32_t* v = &(*indices)[3 * f.prim];
    const glm::vec3 p = f.bary[0] * (*positions)[v[0]] + f.bary[1] * (*positions)[v[1]] +
                        f.bary[2] * (*positions)[v[2]];
    return {p.x, p.y, p.z, true};
  }
  Color resolve(const Color* s, int) const { return s[0]; }
};

struct Target {
  int32_t width;
  std::vector<WorldPos>* out;
  void store(int32_t x, int32_t y, const WorldPos& p) { (*out)[size_t(y) * width + x] = p; }
};

// Stated tolerance, in pixels: the interpolated point lies within 1/100 pixel (measured on the
// plane by the footprint of one pixel there) of the exact hit. Measured in pixels because near
// the horizon one pixel spans metres of floor, and the error of a float barycentric there is a
// fixed fraction of a pixel, not of the distance.
constexpr double kTolerancePx = 0.01;

TEST(Perspective, InterpolatedPositionMatchesAnalyticPlane) {
  constexpr int32_t kW = 256, kH = 192;
  raster::RasterConfig c = counting_config(kW, kH, 1);
  c.shading_rate = raster::ShadingRate::kPerPixel;
  TestRasterizer r(c);
  geometry::Camera cam;
  cam.eye = {0.3f, 1.0f, 0.0f};
  cam.target = {0.3f, 0.2f, -3.0f};
  cam.fov_y_deg = 70;
  const glm::mat4 view = cam.view(), proj = cam.projection(float(kW) / kH);
  // A floor quad from 0.2 to 100 units ahead: far more perspective than any scene needs.
  const std::vector<glm::vec3> quad = {
      {-40, 0, -100}, {40, 0, -100}, {40, 0, -0.2f}, {-40, 0, -0.2f}};
  const std::vector<uint32_t> idx = {0, 3, 2, 0, 2, 1};
  std::vector<raster::ClipVertex> clip;
  geometry::to_clip(quad, proj * view, clip);
  r.rasterizer().begin_frame();
  r.rasterizer().submit_clip(clip.data(), 4, idx.data(), 2, 0);
  std::vector<WorldPos> out(size_t(kW) * kH);
  Target target{kW, &out};
  r.render(PositionShader{&quad, &idx}, target);

  const glm::dmat4 inv = glm::inverse(glm::dmat4(proj) * glm::dmat4(view));
  auto hit = [&](double px, double py) {  // where the ray through window (px, py) meets y = 0
    const double nx = px / kW * 2 - 1, ny = 1 - py / kH * 2;
    const glm::dvec4 a = inv * glm::dvec4(nx, ny, 0, 1), b = inv * glm::dvec4(nx, ny, 1, 1);
    const glm::dvec3 o = glm::dvec3(a) / a.w, e = glm::dvec3(b) / b.w;
    return o + (-o.y / (e.y - o.y)) * (e - o);
  };
  size_t checked = 0;
  double worst = 0;
  for (int32_t y = 0; y < kH; ++y) {
    for (int32_t x = 0; x < kW; ++x) {
      const WorldPos& got = out[size_t(y) * kW + x];
      if (!got.hit) continue;
      const glm::dvec3 want = hit(x + 0.5, y + 0.5);
      const double footprint = std::max(glm::length(hit(x + 1.5, y + 0.5) - want),
                                        glm::length(hit(x + 0.5, y + 1.5) - want));
      const double err = glm::length(glm::dvec3(got.x, got.y, got.z) - want) / footprint;
      worst = std::max(worst, err);
      ++checked;
    }
  }
  EXPECT_GT(checked, size_t(kW) * kH / 3);
  EXPECT_LT(worst, kTolerancePx);
  std::printf("worst interpolation error: %.2e pixel\n", worst);
}

}  // namespace
}  // namespace spectrast::test
