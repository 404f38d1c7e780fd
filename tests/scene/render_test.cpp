// Rendering through the scene layer: OpenEXR round trips (channels, attributes, values), the
// spectral EXR layout, and the screen camera against the rasterizer's window-space entry.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "apps/cli_common.h"
#include "platform/exr_file.h"
#include "tests/raster/harness.h"

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;

const platform::SpectralLibrary& lib() {
  static auto l = apps::load_library();
  return *l;
}

std::unique_ptr<scene::Scene> parse(const std::string& text) {
  return scene::parse_scene(text, "test.json", lib());
}

const char* kSphereScene = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"type": "perspective", "eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_deg": 45},
  "spectral": {"mode": "sampled", "bands": 8},
  "lights": [{"type": "directional", "direction": [-0.3, -0.4, -1], "spectrum": "CIE-D65", "irradiance": 2}],
  "materials": {"m": {"model": "blinn", "kd": "CIE-TCS07", "ks": {"schlick": 0.04}, "shininess": 40}},
  "objects": [{"mesh": {"sphere": {"radius": 1, "segments": 32}}, "material": "m"}]})";

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("spectrast-" + std::to_string(::getpid()) + "-" + name);
}

TEST(ExrRoundTrip, ChannelsAttributesAndValuesReadBack) {
  auto s = parse(kSphereScene);
  scene::RenderOptions o;
  o.xyz = o.spectral_channels = o.depth = o.primid = true;
  scene::Renderer r(*s, o);
  scene::Frame f;
  r.render(f);
  const fs::path exr = temp("roundtrip.exr");
  std::string note;
  ASSERT_EQ(apps::write_outputs(*s, f, exr.string(), "", false, {}, &note), "");
  platform::ExrReadback back;
  ASSERT_EQ(platform::read_exr(exr.string(), &back), "");
  fs::remove(exr);
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.types["R"], platform::ExrType::kHalf);
  EXPECT_EQ(back.types["XYZ.Y"], platform::ExrType::kFloat);
  EXPECT_EQ(back.types["Z"], platform::ExrType::kFloat);
  EXPECT_EQ(back.types["primid"], platform::ExrType::kUint);
  EXPECT_EQ(back.string_attributes["spectralLayoutVersion"], "1.0");
  EXPECT_EQ(back.string_attributes["emissiveUnits"], "W.m^-2.sr^-1");
  ASSERT_TRUE(back.has_chromaticities);
  EXPECT_FLOAT_EQ(back.chromaticities[0], 0.64f);
  EXPECT_FLOAT_EQ(back.chromaticities[7], 0.3290f);
  // Values: half RGB within half precision, float layers exact, UINT exact.
  size_t hits = 0;
  for (size_t i = 0; i < size_t(64 * 48); ++i) {
    EXPECT_NEAR(back.values["G"][i], f.rgb[3 * i + 1], 1e-3 * std::fabs(f.rgb[3 * i + 1]) + 1e-7);
    EXPECT_EQ(back.values["XYZ.Y"][i], f.xyz[3 * i + 1]);
    EXPECT_EQ(back.uints["primid"][i], f.primid[i]);
    if (f.primid[i] != scene::kNoPrimitive) {
      ++hits;
      EXPECT_LT(back.values["Z"][i], 3.0f);
      EXPECT_GT(back.values["Z"][i], 1.9f);
    } else {
      EXPECT_TRUE(std::isinf(back.values["Z"][i]));
    }
  }
  EXPECT_GT(hits, 500u);
  // One spectral channel per band, named by the spectral EXR layout, holding the radiance.
  ASSERT_EQ(f.wavelengths.size(), 8u);
  for (size_t b = 0; b < 8; ++b) {
    const std::string name = platform::spectral_channel_name(f.wavelengths[b]);
    ASSERT_TRUE(back.values.count(name)) << name;
    for (size_t i = 0; i < size_t(64 * 48); i += 97)
      EXPECT_EQ(back.values[name][i], f.spectral[i * 8 + b]);
  }
}

TEST(ExrRoundTrip, SpectralChannelNamesFollowTheLayout) {
  EXPECT_EQ(platform::spectral_channel_name(550), "S0.550,000000nm");
  EXPECT_EQ(platform::spectral_channel_name(374.6875), "S0.374,687500nm");
  EXPECT_EQ(platform::spectral_channel_name(532), "S0.532,000000nm");
}

TEST(ExrRoundTrip, HalfOverflowSwitchesToFloatAndSaysSo) {
  auto s = parse(
      std::string(kSphereScene)
          .replace(std::string(kSphereScene).find("\"irradiance\": 2"), 15, "\"irradiance\": 1e6"));
  scene::Renderer r(*s, {});
  scene::Frame f;
  r.render(f);
  const fs::path exr = temp("bright.exr");
  std::string note;
  ASSERT_EQ(apps::write_outputs(*s, f, exr.string(), "", false, {}, &note), "");
  EXPECT_NE(note.find("half-float range"), std::string::npos);
  platform::ExrReadback back;
  ASSERT_EQ(platform::read_exr(exr.string(), &back), "");
  fs::remove(exr);
  EXPECT_EQ(back.types["R"], platform::ExrType::kFloat);
  float biggest = 0;
  for (float v : back.values["G"]) biggest = std::max(biggest, v);
  EXPECT_GT(biggest, 65504.0f);
}

// The screen camera feeds the window-space entry unchanged: the same coverage and the same
// winning primitive as the rasterizer given the same vertices directly.
TEST(ScreenCamera, MatchesTheWindowSpaceEntry) {
  const char* text = R"({
    "image": {"width": 96, "height": 64},
    "camera": {"type": "screen"},
    "spectral": {"mode": "baked"},
    "lights": [{"direction": [0, 0, 1], "spectrum": "CIE-D65"}],
    "materials": {"a": {"kd": 0.5}, "b": {"kd": "CIE-TCS02"}},
    "objects": [
      {"mesh": {"triangles": [[3.5, 2.25, 0.5], [90.125, 10, 0.5], [40, 60.5, 0.5]]}, "material": "a"},
      {"mesh": {"triangles": [[10, 50, 0.25], [80, 5, 0.25], [95, 63, 0.75]]}, "material": "b"}]})";
  auto s = parse(text);
  scene::RenderOptions o;
  o.primid = true;
  o.depth = true;
  scene::Renderer r(*s, o);
  scene::Frame f;
  r.render(f);
  // The same two triangles straight into the rasterizer, depth test on.
  raster::RasterConfig c;
  c.width = 96;
  c.height = 64;
  TestRasterizer direct(c);
  const std::vector<raster::WindowVertex> v = {{3.5f, 2.25f, 0.5f}, {90.125f, 10, 0.5f},
                                               {40, 60.5f, 0.5f},   {10, 50, 0.25f},
                                               {80, 5, 0.25f},      {95, 63, 0.75f}};
  const std::vector<uint32_t> idx = {0, 1, 2, 3, 4, 5};
  struct PrimShader {
    using Color = uint32_t;
    Color clear_color() const { return scene::kNoPrimitive; }
    Color shade(const raster::Fragment& fr) const { return fr.prim; }
    Color resolve(const Color* x, int) const { return x[0]; }
  };
  struct Target {
    std::vector<uint32_t>* out;
    void store(int32_t x, int32_t y, const uint32_t& p) { (*out)[size_t(y) * 96 + x] = p; }
  };
  std::vector<uint32_t> want(96 * 64);
  Target t{&want};
  direct.rasterizer().begin_frame();
  direct.rasterizer().submit_window(v.data(), 6, idx.data(), 2, 0);
  direct.render(PrimShader{}, t);
  EXPECT_EQ(f.primid, want);
  size_t both = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    if (want[i] == 1) {
      EXPECT_GT(f.rgb[3 * i + 1], 0.0f);  // lit (surfaces face the viewer)
      ++both;
    }
  }
  EXPECT_GT(both, 500u);
}

// The scene in `mode` in float and in fixed point; the fixed plan's range shift.
int render_float_and_fixed(const scene::Scene& s, const char* mode, scene::Frame* fl,
                           scene::Frame* fx) {
  scene::RenderOptions a, b;
  a.mode = b.mode = apps::parse_mode(mode);
  b.numeric = scene::Numeric::kFixed;
  scene::Renderer ra(s, a), rb(s, b);
  ra.render(*fl);
  rb.render(*fx);
  return rb.fixed_plan()->range_shift();
}

TEST(Renderer, FixedAndFloatAgreeOnAScene) {
  auto s = parse(kSphereScene);
  for (const char* mode : {"baked", "sampled:8"}) {
    scene::Frame fa, fb;
    render_float_and_fixed(*s, mode, &fa, &fb);
    double worst = 0;
    for (size_t i = 0; i < fa.rgb.size(); ++i)
      worst = std::max(worst, double(std::fabs(fa.rgb[i] - fb.rgb[i])));
    EXPECT_LT(worst, 2e-3) << mode;
  }
}

// The defect of issue 17: at irradiance 1e9 the sampled fixed kernel's band weights of either
// sign each clipped, and G and B came out -128 on every lit pixel. Each channel must saturate
// towards the float frame's sign, and the saturated samples be counted.
TEST(Renderer, FixedPointSaturatesTowardsTheSignAndCountsIt) {
  std::string text = kSphereScene;
  const std::string dim = "\"irradiance\": 2";
  text.replace(text.find(dim), dim.size(), "\"irradiance\": 1e9");
  auto bright = parse(text);
  for (const char* mode : {"baked", "sampled:16"}) {
    scene::Frame fa, fb;
    EXPECT_GT(render_float_and_fixed(*bright, mode, &fa, &fb), 0) << mode;
    uint64_t at_limit = 0, wrong_way = 0;
    for (size_t i = 0; i < fa.rgb.size() / 3; ++i) {
      bool limit = false;
      for (int c = 0; c < 3; ++c) {
        const float want = std::clamp(fa.rgb[3 * i + c], -128.0f, 128.0f);
        if (std::fabs(fb.rgb[3 * i + c] - want) > 1e-3f * std::max(1.0f, std::fabs(want)))
          ++wrong_way;
        const int32_t q = fb.rgb24[3 * i + c];
        limit = limit || q == INT32_MAX || q == INT32_MIN;
      }
      at_limit += limit ? 1 : 0;
    }
    EXPECT_EQ(wrong_way, 0u) << mode;
    EXPECT_GT(at_limit, 500u) << mode;  // one sample a pixel: each saturated sample is a pixel
    EXPECT_EQ(fb.saturated_samples, at_limit) << mode;
  }
  auto s = parse(kSphereScene);  // irradiance 2: nothing saturates, nothing is scaled
  scene::Frame fa, fb;
  EXPECT_EQ(render_float_and_fixed(*s, "sampled:8", &fa, &fb), 0);
  EXPECT_EQ(fb.saturated_samples, 0u);
}

TEST(Renderer, RefusesCombinationsItCannotRender) {
  auto s = parse(kSphereScene);
  scene::RenderOptions o;
  o.numeric = scene::Numeric::kFixed;
  o.mode = apps::parse_mode("reference");
  EXPECT_THROW(scene::Renderer(*s, o), scene::SceneError);
  scene::RenderOptions p;
  p.mode = apps::parse_mode("baked");
  p.spectral_channels = true;
  EXPECT_THROW(scene::Renderer(*s, p), scene::SceneError);
}

std::string with_lights(const std::string& lights) {
  std::string text = kSphereScene;
  const size_t a = text.find(R"("lights": [)"), b = text.find("}],", a);
  return text.replace(a, b + 3 - a, R"("lights": [)" + lights + "],");
}

// A hemisphere light is a sky dome and a ground dome, an ambient light two domes of one
// spectrum (spectral/dome.h), in every mode and tier.
TEST(Renderer, HemisphereAndAmbientLightsAreDomes) {
  auto hemi = parse(with_lights(R"({"type": "hemisphere", "up": [0, 2, 0], "spectrum": "CIE-D65",
      "irradiance": 1, "ground": {"spectrum": "CIE-A", "irradiance": 0.25}})"));
  ASSERT_EQ(hemi->lights.size(), 2u);
  EXPECT_EQ(hemi->lights[0].type, spectral::LightType::kDome);
  EXPECT_EQ(hemi->lights[0].direction.y, -2.0);  // minus its axis: the sky lies up
  EXPECT_EQ(hemi->lights[1].direction.y, 2.0);
  EXPECT_DOUBLE_EQ(hemi->lights[1].irradiance, 0.25);
  auto ambient = parse(with_lights(R"({"type": "ambient", "irradiance": 0.5})"));
  ASSERT_EQ(ambient->lights.size(), 2u);
  EXPECT_EQ(ambient->lights[0].direction.z, -ambient->lights[1].direction.z);
  // Ambient light on a Lambert sphere: every pixel the sphere covers has the same colour.
  std::string lambert = with_lights(R"({"type": "ambient", "irradiance": 0.5})");
  const std::string blinn = R"("model": "blinn", "kd": "CIE-TCS07", "ks": {"schlick": 0.04})";
  lambert.replace(lambert.find(blinn), blinn.size(), R"("model": "lambert", "kd": "CIE-TCS07")");
  auto flat = parse(lambert);
  scene::Renderer r(*flat, {});
  scene::Frame f;
  r.render(f);
  const size_t centre = 3 * (size_t(24) * 64 + 32), edge = 3 * (size_t(24) * 64 + 45);
  EXPECT_GT(f.rgb[centre + 1], 0.05f);
  EXPECT_NEAR(f.rgb[edge + 1], f.rgb[centre + 1], 1e-5f);
  // The fixed tiers draw the hemisphere as baked float does, to within their Q8.24 rounding.
  scene::RenderOptions baked;
  baked.mode = apps::parse_mode("baked");
  scene::Frame want;
  scene::Renderer(*hemi, baked).render(want);
  for (const scene::Numeric numeric : {scene::Numeric::kFixed, scene::Numeric::kFixedMcu}) {
    scene::RenderOptions o = baked;
    o.numeric = numeric;
    scene::Frame got;
    scene::Renderer(*hemi, o).render(got);
    float worst = 0;
    for (size_t i = 0; i < want.rgb.size(); ++i)
      worst = std::max(worst, std::fabs(got.rgb[i] - want.rgb[i]));
    EXPECT_LT(worst, 2e-4f) << to_string(numeric);
  }
}

}  // namespace
}  // namespace spectrast::test

namespace spectrast::test {
namespace {

// RenderOptions::srgb8 gives the bytes of the float frame encoded afterwards, whether the tiles
// encode as they resolve (baked float, sRGB image) or the frame is encoded once drawn.
void expect_srgb8_equals_the_encoded_frame(const std::string& scene_text, scene::RenderOptions o) {
  auto s = parse(scene_text);
  scene::Renderer linear(*s, o);
  scene::Frame f;
  linear.render(f);
  o.srgb8 = true;
  scene::Renderer display(*s, o);
  scene::Frame d;
  display.render(d);
  const std::vector<uint8_t> want = apps::srgb8(*s, f);
  ASSERT_EQ(d.srgb8.size(), want.size());
  EXPECT_EQ(d.srgb8, want);
  EXPECT_GT(std::count_if(want.begin(), want.end(), [](uint8_t v) { return v > 16; }), 500);
}

std::string baked(std::string text) {
  const std::string sampled = R"("mode": "sampled", "bands": 8)";
  return text.replace(text.find(sampled), sampled.size(), R"("mode": "baked")");
}

TEST(Srgb8Frame, TilesEncodingAsTheyResolveGiveTheEncodedFloatFrame) {
  expect_srgb8_equals_the_encoded_frame(baked(kSphereScene), {});
  scene::RenderOptions two;
  two.threads = 2;
  expect_srgb8_equals_the_encoded_frame(baked(kSphereScene), two);
}

TEST(Srgb8Frame, OtherFramesAreEncodedOnceDrawn) {
  expect_srgb8_equals_the_encoded_frame(kSphereScene, {});  // sampled: no block shading
  scene::RenderOptions fixed;
  fixed.numeric = scene::Numeric::kFixed;
  expect_srgb8_equals_the_encoded_frame(baked(kSphereScene), fixed);
  std::string p3 = baked(kSphereScene);
  p3.replace(p3.find(R"("height": 48})"), 13, R"("height": 48, "color_space": "display-p3"})");
  expect_srgb8_equals_the_encoded_frame(p3, {});
}

}  // namespace
}  // namespace spectrast::test
