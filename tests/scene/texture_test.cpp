// Textures of reflectance: the sampler's rules (OpenGL 4.6 section 8.14), the analytic
// derivatives against finite differences of the projective map, PNG and JPEG decoding, and the
// frame: a texture of one colour renders as the untextured material of that colour's spectrum,
// baked blends its texel responses to the reference's per-band sums, and (0, 0) is the image's
// top-left texel.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <jpeglib.h>

#include "apps/cli_common.h"
#include "platform/image_decode.h"
#include "platform/png_writer.h"
#include "scene/rgb_uplift_tables.h"
#include "scene/scene_error.h"
#include "scene/texture_lookup.h"
#include "tests/support/base64.h"

namespace spectrast::test {
namespace {

namespace fs = std::filesystem;
using spectral::TextureFootprint;

const platform::SpectralLibrary& lib() {
  static auto l = apps::load_library();
  return *l;
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("spectrast-tex-" + std::to_string(::getpid()) + "-" + name);
}

// The weight each texel gets, summed over the taps.
std::map<uint32_t, float> weights(const TextureFootprint& f) {
  std::map<uint32_t, float> w;
  for (int k = 0; k < f.count; ++k) w[f.tap[k].texel] += f.tap[k].weight;
  return w;
}

TEST(TextureSampler, TheChainHalvesDownToOneTexel) {
  spectral::TextureShape s;
  ASSERT_TRUE(spectral::make_texture_shape(5, 3, {}, &s));
  ASSERT_EQ(s.level_count, 4);  // 5x3, 3x2, 2x1, 1x1
  EXPECT_EQ(s.level[1].width, 3u);
  EXPECT_EQ(s.level[1].height, 2u);
  EXPECT_EQ(s.level[3].first, 15u + 6u + 2u);
  EXPECT_EQ(s.texel_count, 24u);
  EXPECT_FALSE(spectral::make_texture_shape(0, 3, {}, &s));
  EXPECT_FALSE(spectral::make_texture_shape(40000, 3, {}, &s));
}

TEST(TextureSampler, WrapModesAndFiltersFollowOpenGL) {
  spectral::TextureSampler sampler;
  sampler.mag = spectral::TextureFilter::kNearest;
  spectral::TextureShape s;
  ASSERT_TRUE(spectral::make_texture_shape(5, 1, sampler, &s));
  const auto texel_at = [&](float u) {
    const TextureFootprint f = spectral::texture_footprint(s, u, 0.5f, -1);
    EXPECT_EQ(f.count, 1);
    return f.tap[0].texel;
  };
  EXPECT_EQ(texel_at(-0.1f), 4u);  // repeat: 0.9
  s.sampler.wrap_s = spectral::TextureWrap::kClampToEdge;
  EXPECT_EQ(texel_at(-0.1f), 0u);
  EXPECT_EQ(texel_at(7.0f), 4u);
  s.sampler.wrap_s = spectral::TextureWrap::kMirroredRepeat;
  EXPECT_EQ(texel_at(-0.1f), 0u);  // the mirror of 0.1
  EXPECT_EQ(texel_at(1.1f), 4u);   // the mirror of 0.9
  // Bilinear at a texel's centre takes that texel alone.
  s.sampler.mag = spectral::TextureFilter::kLinear;
  std::map<uint32_t, float> w = weights(spectral::texture_footprint(s, 0.5f, 0.5f, -1));
  EXPECT_FLOAT_EQ(w[2], 1.0f);
  // Between two centres, half each.
  w = weights(spectral::texture_footprint(s, 0.4f, 0.5f, -1));
  EXPECT_FLOAT_EQ(w[1], 0.5f);
  EXPECT_FLOAT_EQ(w[2], 0.5f);
  // Not finite: texel 0, never past the chain. Far outside [0, 1], in every wrap mode: inside it.
  EXPECT_EQ(spectral::texture_footprint(s, NAN, 0.5f, 0).tap[0].texel, 0u);
  for (const spectral::TextureWrap wrap :
       {spectral::TextureWrap::kRepeat, spectral::TextureWrap::kClampToEdge,
        spectral::TextureWrap::kMirroredRepeat}) {
    s.sampler.wrap_s = s.sampler.wrap_t = wrap;
    for (const float u : {1e30f, -3e38f, 8388609.0f, -16777215.0f, 1.0f, -1e-9f, 2.0f}) {
      for (const float lambda : {-1.0f, 0.7f, 30.0f}) {
        const TextureFootprint f = spectral::texture_footprint(s, u, -u, lambda);
        for (int k = 0; k < f.count; ++k) ASSERT_LT(f.tap[k].texel, s.texel_count) << u;
      }
    }
  }
}

TEST(TextureSampler, TrilinearBlendsTwoLevelsByLambdasFraction) {
  spectral::TextureShape s;
  ASSERT_TRUE(spectral::make_texture_shape(8, 8, {}, &s));  // levels 8, 4, 2, 1
  const TextureFootprint f = spectral::texture_footprint(s, 0.3f, 0.6f, 1.25f);
  float level1 = 0, level2 = 0, sum = 0;
  for (int k = 0; k < f.count; ++k) {
    const uint32_t t = f.tap[k].texel;
    sum += f.tap[k].weight;
    if (t >= s.level[1].first && t < s.level[2].first) level1 += f.tap[k].weight;
    if (t >= s.level[2].first && t < s.level[3].first) level2 += f.tap[k].weight;
  }
  EXPECT_NEAR(sum, 1.0f, 1e-6);
  EXPECT_NEAR(level1, 0.75f, 1e-6);
  EXPECT_NEAR(level2, 0.25f, 1e-6);
  // MIPMAP_NEAREST: d = ceil(lambda + 1/2) - 1, halves going down.
  s.sampler.mip = spectral::MipFilter::kNearest;
  s.sampler.min = spectral::TextureFilter::kNearest;
  const auto level_of = [&](float lambda) {
    const uint32_t t = spectral::texture_footprint(s, 0.3f, 0.6f, lambda).tap[0].texel;
    int l = 0;
    while (l + 1 < s.level_count && t >= s.level[l + 1].first) ++l;
    return l;
  };
  EXPECT_EQ(level_of(1.5f), 1);
  EXPECT_EQ(level_of(1.51f), 2);
  EXPECT_EQ(level_of(9.0f), 3);  // past the last level: the last
  // lambda = log2 of the larger axis' texel step: 4 texels a pixel is level 2.
  EXPECT_NEAR(spectral::texture_lod(s, 0.5f, 0, 0, 0.25f), 2.0f, 1e-4);
}

TEST(TextureSpectra, ThePeakIsTheLargestValueOverTheRange) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> c(-40, 40);
  for (int trial = 0; trial < 500; ++trial) {
    const float k[3] = {c(rng), c(rng), c(rng) / 4};
    double brute = 0;
    for (int i = 0; i <= 47000; ++i)
      brute = std::max(brute, spectral::sigmoid_polynomial_at<double>(k, i / 47000.0));
    EXPECT_NEAR(spectral::sigmoid_polynomial_peak(k), brute, 1e-7) << trial;
    EXPECT_GE(spectral::sigmoid_polynomial_peak(k), brute - 1e-12);
  }
}

TEST(TextureLightGroups, ProportionalSpectraShareOneResponse) {
  spectral::PreparedLights<double> lights;
  lights.count = 4;
  for (uint32_t i = 0; i < 10; ++i) {
    lights.light[0].power[i] = 1 + i;          // a spectrum
    lights.light[1].power[i] = 0.5 * (1 + i);  // the same at half the power
    lights.light[2].power[i] = 10.0 - i;       // another spectrum
    lights.light[3].power[i] = 0;              // dark: the first's at zero power
  }
  const spectral::TextureLightGroups g = spectral::group_light_spectra(lights, 10);
  ASSERT_EQ(g.count, 2u);
  EXPECT_EQ(g.group[1], 0);
  EXPECT_FLOAT_EQ(g.scale[1], 0.5f);
  EXPECT_EQ(g.group[2], 1);
  EXPECT_EQ(g.group[3], 0);
  EXPECT_FLOAT_EQ(g.scale[3], 0.0f);
  lights.light[1].power[4] *= 1.001;  // no longer proportional
  EXPECT_EQ(spectral::group_light_spectra(lights, 10).count, 3u);
}

// The perspective-correct (u, v) at pixel (px, py), from the projected vertices (every w > 0):
// screen-linear barycentrics over 1/w, the textbook route, in double.
glm::dvec2 uv_at_pixel(const float x[3], const float y[3], const float w[3], const glm::vec2 uv[3],
                       double px, double py, double width, double height) {
  double sx[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    sx[k] = (x[k] / w[k] + 1) * width / 2;
    sy[k] = (1 - y[k] / w[k]) * height / 2;
  }
  const auto edge = [&](int a, int b) {
    return (sx[b] - sx[a]) * (py - sy[a]) - (sy[b] - sy[a]) * (px - sx[a]);
  };
  const double l[3] = {edge(1, 2), edge(2, 0), edge(0, 1)};
  double den = 0;
  glm::dvec2 num(0);
  for (int k = 0; k < 3; ++k) {
    den += l[k] / w[k];
    num += l[k] / w[k] * glm::dvec2(uv[k]);
  }
  return num / den;
}

TEST(TextureLod, AnalyticDerivativesMatchFiniteDifferencesOfTheProjection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> c(-3, 3), wd(0.5f, 6), t(-2, 2);
  const double width = 640, height = 480;
  for (int trial = 0; trial < 200; ++trial) {
    float x[3], y[3], w[3];
    glm::vec2 uv[3];
    for (int k = 0; k < 3; ++k)
      x[k] = c(rng), y[k] = c(rng), w[k] = wd(rng), uv[k] = {t(rng), t(rng)};
    const scene::shading::TriangleTexcoords tri =
        scene::shading::triangle_texcoords(x, y, w, uv, float(2 / width), float(-2 / height));
    ASSERT_TRUE(tri.has_derivatives);
    // A point inside: perspective-correct barycentrics b, and the pixel it projects to.
    std::uniform_real_distribution<float> u01(0.1f, 1);
    float b[3] = {u01(rng), u01(rng), u01(rng)};
    const float sum = b[0] + b[1] + b[2];
    for (float& v : b) v /= sum;
    double X = 0, Y = 0, W = 0;
    for (int k = 0; k < 3; ++k) X += b[k] * x[k], Y += b[k] * y[k], W += b[k] * w[k];
    const double px = (X / W + 1) * width / 2, py = (1 - Y / W) * height / 2;
    const scene::shading::TexcoordsAt a = scene::shading::texcoords_at(tri, b);
    const glm::dvec2 at = uv_at_pixel(x, y, w, uv, px, py, width, height);
    const double h = 1e-3;
    const glm::dvec2 dx = (uv_at_pixel(x, y, w, uv, px + h, py, width, height) -
                           uv_at_pixel(x, y, w, uv, px - h, py, width, height)) /
                          (2 * h);
    const glm::dvec2 dy = (uv_at_pixel(x, y, w, uv, px, py + h, width, height) -
                           uv_at_pixel(x, y, w, uv, px, py - h, width, height)) /
                          (2 * h);
    const double scale = glm::length(dx) + glm::length(dy) + 1e-6;
    EXPECT_NEAR(a.uv.x, at.x, 1e-4 * (1 + std::fabs(at.x)));
    EXPECT_NEAR(a.ddx.x, dx.x, 2e-3 * scale) << trial;
    EXPECT_NEAR(a.ddx.y, dx.y, 2e-3 * scale) << trial;
    EXPECT_NEAR(a.ddy.x, dy.x, 2e-3 * scale) << trial;
    EXPECT_NEAR(a.ddy.y, dy.y, 2e-3 * scale) << trial;
  }
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string decode(const std::string& bytes, platform::DecodedImage* out) {
  return platform::decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), out);
}

TEST(ImageDecode, APngReadsBackItsBytes) {
  std::vector<uint8_t> rgb(3 * 7 * 5);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(i * 37);
  const fs::path p = temp("round.png");
  ASSERT_EQ(platform::write_png_rgb8(p.string(), 7, 5, rgb), "");
  const std::string bytes = read_bytes(p);
  fs::remove(p);
  platform::DecodedImage image;
  ASSERT_EQ(decode(bytes, &image), "");
  ASSERT_EQ(image.width, 7u);
  ASSERT_EQ(image.height, 5u);
  for (size_t i = 0; i < 35; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(image.rgba[4 * i + c], rgb[3 * i + c]);
    EXPECT_EQ(image.rgba[4 * i + 3], 255);
  }
  // Cut short, it is an error that says so, with nothing decoded.
  EXPECT_NE(decode(bytes.substr(0, bytes.size() / 2), &image).find("PNG"), std::string::npos);
  EXPECT_TRUE(image.rgba.empty());
  EXPECT_EQ(decode("GIF89a......", &image), "not a PNG or JPEG image");
}

// A w x h JPEG of one colour, by libjpeg itself.
std::string jpeg_of(int w, int h, const uint8_t rgb[3]) {
  jpeg_compress_struct info;
  jpeg_error_mgr error;
  info.err = jpeg_std_error(&error);
  jpeg_create_compress(&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = JDIMENSION(w), info.image_height = JDIMENSION(h);
  info.input_components = 3, info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 95, TRUE);
  jpeg_start_compress(&info, TRUE);
  std::vector<uint8_t> row(size_t(3 * w));
  for (int x = 0; x < w; ++x) std::copy(rgb, rgb + 3, row.begin() + 3 * x);
  while (info.next_scanline < info.image_height) {
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&info, &r, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::string out(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return out;
}

TEST(ImageDecode, AJpegDecodesToItsColour) {
  const uint8_t colour[3] = {200, 120, 40};
  const std::string bytes = jpeg_of(16, 8, colour);
  platform::DecodedImage image;
  ASSERT_EQ(decode(bytes, &image), "");
  ASSERT_EQ(image.width, 16u);
  ASSERT_EQ(image.height, 8u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.rgba[4 * 37 + c], colour[c], 3);
  EXPECT_NE(decode(bytes.substr(0, 40), &image).find("JPEG"), std::string::npos);
  EXPECT_TRUE(image.rgba.empty());
}

// A scene of one plane seen head-on, filling a 64 x 64 image, with material m, under an F11
// and an A light (two spectra: two groups of texel responses), or D65 alone.
std::string plane_scene(const std::string& mode, const std::string& material, bool d65 = false) {
  const std::string lights =
      d65 ? R"([{"type": "directional", "direction": [0, 0, -1], "spectrum": "CIE-D65"}])"
          : R"([{"type": "directional", "direction": [0.2, -0.3, -1], "spectrum": "CIE-F11",
                 "irradiance": 1},
                {"type": "point", "position": [0.5, 0.5, 1], "spectrum": "CIE-A",
                 "irradiance": 0.3}])";
  return R"({"image": {"width": 64, "height": 64},
    "camera": {"eye": [0, 0, 2.2], "target": [0, 0, 0], "fov_y_deg": 40},
    "spectral": {"mode": ")" +
         mode + R"("}, "lights": )" + lights + R"(, "materials": {"m": )" + material + R"(},
    "objects": [{"mesh": {"plane": {"size": [1.6, 1.6]}}, "material": "m"}]})";
}

scene::Frame render(const std::string& text, const std::string& path) {
  const auto s = scene::parse_scene(text, path, lib());
  scene::Renderer r(*s, {});
  scene::Frame f;
  r.render(f);
  return f;
}

fs::path write_png(const std::string& name, int w, int h, const std::vector<uint8_t>& rgb) {
  const fs::path p = temp(name);
  EXPECT_EQ(platform::write_png_rgb8(p.string(), w, h, rgb), "");
  return p;
}

float largest(const std::vector<float>& v) {
  float m = 0;
  for (const float x : v) m = std::max(m, std::fabs(x));
  return m;
}

TEST(TexturedFrame, OneColourRendersAsTheUntexturedMaterialOfItsSpectrum) {
  const uint8_t srgb[3] = {180, 90, 40};
  const fs::path png = write_png("flat.png", 4, 4, std::vector<uint8_t>(48, 0));
  {
    std::vector<uint8_t> rgb(48);
    for (size_t i = 0; i < 16; ++i) std::copy(srgb, srgb + 3, rgb.begin() + 3 * i);
    ASSERT_EQ(platform::write_png_rgb8(png.string(), 4, 4, rgb), "");
  }
  // The texel's spectrum, as the texture builds it: sRGB decoded, uplifted by the table.
  double linear[3];
  for (int c = 0; c < 3; ++c) {
    const double v = srgb[c] / 255.0;
    linear[c] = 0.75 * (v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
  }
  const spectral::SigmoidPolynomial s =
      spectral::uplift(*scene::uplift_table(spectral::kSrgb), linear[0], linear[1], linear[2]);
  std::string nm_list, values;
  for (int nm = 360; nm <= 830; ++nm) {
    char n[16], v[32];
    std::snprintf(n, sizeof n, "%s%d", nm > 360 ? ", " : "", nm);
    std::snprintf(v, sizeof v, "%s%.9g", nm > 360 ? ", " : "", s.at(nm));
    nm_list.append(n);
    values.append(v);
  }
  const std::string table = R"({"nm": [)" + nm_list + R"(], "value": [)" + values + "]}";
  for (const char* mode : {"reference", "baked"}) {
    const scene::Frame textured = render(
        plane_scene(mode, R"({"model": "phong", "kd": {"texture": ")" + png.string() +
                              R"(", "factor": [0.75, 0.75, 0.75]}, "ks": 0.05, "shininess": 20})"),
        "test.json");
    const scene::Frame flat = render(plane_scene(mode, R"({"model": "phong", "kd": )" + table +
                                                           R"(, "ks": 0.05, "shininess": 20})"),
                                     "test.json");
    const float scale = largest(flat.rgb);
    ASSERT_GT(scale, 0.01f);
    for (size_t i = 0; i < flat.rgb.size(); ++i)
      ASSERT_NEAR(textured.rgb[i], flat.rgb[i], 2e-5f * scale) << mode << " at " << i / 3;
  }
  fs::remove(png);
}

TEST(TexturedFrame, BakedBlendsTexelResponsesToTheReferencesSums) {
  std::vector<uint8_t> rgb(3 * 16 * 16);
  std::mt19937 rng(3);
  // Colours short of saturation: a saturated texel's spectrum nears 1 somewhere, and with the
  // Schlick k_s below it would fail the energy check (tested in BadTexturesAreErrorsAtTheirPlace).
  for (uint8_t& v : rgb) v = uint8_t(120 + rng() % 40);
  const fs::path png = write_png("noise.png", 16, 16, rgb);
  const std::string m =
      R"({"model": "blinn", "kd": {"texture": ")" + png.string() +
      R"(", "factor": [0.8, 0.8, 0.8]}, "ks": {"schlick": 0.02}, "shininess": 30})";
  // Blinn with Schlick: sampled cannot bake its bands' sums, baked's Fresnel is a table (bake.h):
  // compare Lambert-term-only pixels too, by a Lambert material.
  for (const std::string& material :
       {m, R"({"model": "lambert", "kd": {"texture": ")" + png.string() + R"("}})"}) {
    const scene::Frame reference = render(plane_scene("reference", material), "test.json");
    const scene::Frame baked = render(plane_scene("baked", material), "test.json");
    const float scale = largest(reference.rgb);
    ASSERT_GT(scale, 0.01f);
    for (size_t i = 0; i < reference.rgb.size(); ++i)
      ASSERT_NEAR(baked.rgb[i], reference.rgb[i], 2e-4f * scale) << i / 3;
  }
  fs::remove(png);
}

TEST(TexturedFrame, TexelZeroZeroIsTheImagesTopLeft) {
  // 2 x 2: red top-left, green top-right, blue bottom-left, white bottom-right; nearest-looking
  // quadrants (each quadrant's middle is a texel centre's neighbourhood, blended little).
  const std::vector<uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  const fs::path png = write_png("quadrants.png", 2, 2, rgb);
  const scene::Frame f = render(
      plane_scene("baked", R"({"kd": {"texture": ")" + png.string() + R"("}})", true), "test.json");
  const auto at = [&](int x, int y) { return &f.rgb[3 * (size_t(y) * 64 + x)]; };
  const float* tl = at(20, 20);
  const float* tr = at(43, 20);
  const float* bl = at(20, 43);
  const float* br = at(43, 43);
  EXPECT_GT(tl[0], 3 * tl[1]);
  EXPECT_GT(tr[1], 3 * tr[0]);
  EXPECT_GT(bl[2], 3 * bl[0]);
  EXPECT_GT(br[1], 0.5f * br[0]);
  EXPECT_GT(br[2], 0.5f * br[0]);
  fs::remove(png);
}

TEST(TexturedFrame, BadTexturesAreErrorsAtTheirPlace) {
  const fs::path junk = temp("junk.png");
  std::ofstream(junk) << "not an image";
  const auto message = [](const std::string& text) {
    try {
      scene::parse_scene(text, "scene.json", lib());
    } catch (const scene::SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string m =
      message(plane_scene("baked", R"({"kd": {"texture": ")" + junk.string() + R"("}})"));
  EXPECT_NE(m.find("/materials/m/kd/texture"), std::string::npos) << m;
  EXPECT_NE(m.find("not a PNG or JPEG image"), std::string::npos) << m;
  m = message(plane_scene("baked", R"({"kd": {"texture": "/no/such.png"}})"));
  EXPECT_NE(m.find("cannot read image file /no/such.png"), std::string::npos) << m;
  m = message(
      plane_scene("baked", R"({"kd": {"texture": ")" + junk.string() + R"(", "wrap": "tile"}})"));
  EXPECT_NE(m.find("/materials/m/kd/wrap"), std::string::npos) << m;
  fs::remove(junk);
  // A saturated red's spectrum nears 1 at 830 nm at any brightness: with k_s 0.04 the texture's
  // largest k_d plus k_s passes 1, an error naming the texture's bound.
  const fs::path red = write_png("red.png", 1, 1, {120, 0, 0});
  m = message(plane_scene("baked", R"({"model": "blinn", "kd": {"texture": ")" + red.string() +
                                       R"("}, "ks": {"schlick": 0.04}})"));
  EXPECT_NE(m.find("/materials/m: the texture's largest kd"), std::string::npos) << m;
  EXPECT_EQ(message(plane_scene(
                "baked", R"({"model": "blinn", "kd": {"texture": ")" + red.string() + R"("}})")),
            "");  // without k_s it is a reflectance
  fs::remove(red);
  // A textured material on a mesh without texture coordinates: an error naming the object.
  const fs::path png = write_png("one.png", 1, 1, {10, 20, 30});
  const auto s = scene::parse_scene(
      R"({"lights": [{"direction": [0, 0, -1]}],
          "materials": {"m": {"kd": {"texture": ")" +
          png.string() + R"("}}},
          "objects": [{"mesh": {"sphere": {}}, "material": "m"}]})",
      "scene.json", lib());
  try {
    scene::Renderer r(*s, {});
    ADD_FAILURE() << "rendered a texture without texture coordinates";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0"), std::string::npos) << e.what();
  }
  fs::remove(png);
}

// A glTF file of one textured triangle: its texture coordinates (NaN where asked), and an image
// that is a data URI of `image` bytes or the file `uri`; `texture` the material's texture index.
std::string textured_gltf(const std::string& image, const std::string& uri, int texture,
                          bool nan_texcoord) {
  const float data[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 1, 1, 0};  // positions, then uvs
  std::string bin(reinterpret_cast<const char*>(data), sizeof data);
  if (nan_texcoord) {
    const float nan = NAN;
    std::memcpy(&bin[36], &nan, 4);
  }
  const std::string image_json =
      uri.empty() ? R"({"uri": "data:image/png;base64,)" + base64(image) + R"("})"
                  : R"({"uri": ")" + uri + R"("})";
  const std::string text = R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,)" +
                           base64(bin) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
    "images": [)" + image_json +
                           R"(], "textures": [{"source": 0}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": )" +
                           std::to_string(texture) + R"(}, "metallicFactor": 0}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
  const fs::path p = temp("textured.gltf");
  std::ofstream(p) << text;
  return p.string();
}

std::string gltf_error(const std::string& file) {
  try {
    scene::parse_scene(R"({"lights": [{"direction": [0, 0, -1]}], "materials": {},
                           "objects": [{"gltf": ")" +
                           file + R"("}]})",
                       "scene.json", lib());
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(TexturedGltf, ABaseColourTextureIsKdAndBadImagesAreErrorsAtTheirPath) {
  std::vector<uint8_t> rgb = {200, 50, 50, 50, 200, 50, 50, 50, 200, 250, 250, 250};
  const fs::path png = write_png("gltf-texture.png", 2, 2, rgb);
  const std::string bytes = read_bytes(png);
  {
    const auto s = scene::parse_scene(R"({"lights": [{"direction": [0, 0, -1]}], "materials": {},
        "objects": [{"gltf": ")" + textured_gltf(bytes, "", 0, false) +
                                          R"("}]})",
                                      "scene.json", lib());
    ASSERT_EQ(s->materials.size(), 1u);
    ASSERT_NE(s->materials[0].kd_texture, nullptr);
    EXPECT_EQ(s->materials[0].kd_texture->shape.level[0].width, 2u);
    ASSERT_EQ(s->objects[0].mesh.uvs.size(), 3u);
    EXPECT_EQ(s->objects[0].mesh.uvs[2], glm::vec2(1, 0));
  }
  // Undecodable bytes, an image file that is not there, a texture past the file's, a texture
  // coordinate that is not finite, an image of zero size: each names the glTF path.
  std::string m = gltf_error(textured_gltf("not an image", "", 0, false));
  EXPECT_NE(m.find("images[0]: not a PNG or JPEG image"), std::string::npos) << m;
  m = gltf_error(textured_gltf("", "missing.png", 0, false));
  EXPECT_NE(m.find("cannot read image file"), std::string::npos) << m;
  EXPECT_NE(m.find("missing.png"), std::string::npos) << m;
  m = gltf_error(textured_gltf(bytes, "", 3, false));
  EXPECT_NE(m.find("materials[0].pbrMetallicRoughness.baseColorTexture.index: no texture 3"),
            std::string::npos)
      << m;
  m = gltf_error(textured_gltf(bytes, "", 0, true));
  EXPECT_NE(m.find("attributes.TEXCOORD_0: element 0 is not finite"), std::string::npos) << m;
  const std::string zero =
      read_bytes(fs::path(SPECTRAST_SOURCE) / "tests/fuzz/corpus/image/zero-width.png");
  ASSERT_FALSE(zero.empty());
  m = gltf_error(textured_gltf(zero, "", 0, false));
  EXPECT_NE(m.find("images[0]: cannot read the PNG"), std::string::npos) << m;
  fs::remove(png);
  fs::remove(temp("textured.gltf"));
}

}  // namespace
}  // namespace spectrast::test
