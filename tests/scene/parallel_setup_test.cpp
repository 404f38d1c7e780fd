// Setup and binning split over threads (scene/parallel_setup.h) give the frame that one thread
// gives, bit for bit, in every numeric path, with near-plane clipping and culling in play.
#include <gtest/gtest.h>

#include "apps/cli_common.h"
#include "scene/renderer.h"
#include "scene/scene.h"

namespace spectrast::test {
namespace {

// A 32,160-triangle scene, three shares' worth: a sphere whose near cap the near plane cuts
// (eye 0.5 from its surface, near 0.45) and a smaller sphere inside it.
const char* kScene = R"({
  "image": {"width": 96, "height": 64},
  "camera": {"type": "perspective", "eye": [0.3, 0.2, 1.4], "target": [0, 0, 0], "up": [0, 1, 0],
             "fov_y_deg": 70, "near": 0.45},
  "spectral": {"mode": "baked"},
  "lights": [{"type": "directional", "direction": [-0.3, -0.4, -1], "spectrum": "CIE-D65", "irradiance": 2}],
  "materials": {"m": {"model": "blinn", "kd": "CIE-TCS07", "ks": 0.04, "shininess": 40}},
  "objects": [{"mesh": {"sphere": {"radius": 1, "segments": 180}}, "material": "m"},
              {"mesh": {"sphere": {"radius": 0.5, "segments": 12}}, "material": "m"}]})";

struct Result {
  scene::Frame frame;
  raster::FrameStats stats;
};

Result render(unsigned threads, scene::Numeric numeric) {
  static const auto library = apps::load_library();
  static const auto s = scene::parse_scene(kScene, "parallel.json", *library);
  scene::RenderOptions o;
  o.threads = threads;
  o.numeric = numeric;
  o.depth = o.primid = true;
  scene::Renderer r(*s, o);
  Result out;
  r.render(out.frame);
  r.render(out.frame);  // a second frame reuses the shares' bins
  out.stats = r.stats();
  return out;
}

TEST(ParallelSetup, FramesAreBitIdenticalForAnyNumberOfShares) {
  for (scene::Numeric numeric :
       {scene::Numeric::kFloat, scene::Numeric::kFixed, scene::Numeric::kFixedMcu}) {
    const Result one = render(1, numeric);
    EXPECT_GT(one.stats.clipped, 0u);
    EXPECT_GT(one.stats.drawn, 2000u);
    EXPECT_GT(one.stats.culled, 0u);
    EXPECT_EQ(one.stats.accounted(), one.stats.submitted);
    for (unsigned threads : {2u, 3u}) {
      const Result many = render(threads, numeric);
      const char* name = scene::to_string(numeric);
      EXPECT_EQ(many.frame.rgb, one.frame.rgb) << name << ", " << threads << " threads";
      EXPECT_EQ(many.frame.rgb24, one.frame.rgb24) << name << ", " << threads << " threads";
      EXPECT_EQ(many.frame.depth, one.frame.depth) << name << ", " << threads << " threads";
      EXPECT_EQ(many.frame.primid, one.frame.primid) << name << ", " << threads << " threads";
      EXPECT_EQ(many.stats.submitted, one.stats.submitted);
      EXPECT_EQ(many.stats.drawn, one.stats.drawn);
      EXPECT_EQ(many.stats.culled, one.stats.culled);
      EXPECT_EQ(many.stats.clipped, one.stats.clipped);
      EXPECT_EQ(many.stats.setups, one.stats.setups);
    }
  }
}

TEST(ParallelSetup, SplitsIntoConsecutiveSharesOfEnoughTriangles) {
  raster::RasterConfig base;
  base.width = 64;
  base.height = 64;
  std::vector<uint32_t> indices;
  for (uint32_t t = 0; t < 3 * scene::ParallelSetup::kMinShareTriangles; ++t) {
    for (uint32_t k = 0; k < 3; ++k) indices.push_back(t + k);
  }
  scene::ParallelSetup setup;
  ASSERT_EQ(setup.init(base, indices, uint32_t(indices.size() / 3 + 2), 8),
            raster::ConfigError::kOk);
  EXPECT_EQ(setup.count(), 3u);  // limited by the triangles, not the 8 threads
  ASSERT_EQ(setup.init(base, indices, uint32_t(indices.size() / 3 + 2), 2),
            raster::ConfigError::kOk);
  EXPECT_EQ(setup.count(), 2u);
  indices.resize(3 * (scene::ParallelSetup::kMinShareTriangles + 10));
  ASSERT_EQ(setup.init(base, indices, uint32_t(indices.size() / 3 + 2), 8),
            raster::ConfigError::kOk);
  EXPECT_EQ(setup.count(), 1u);
}

}  // namespace
}  // namespace spectrast::test
