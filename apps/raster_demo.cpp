// Renders the built-in scene (a torus inside a UV sphere over a ground quad) through the tile
// rasterizer with 4x MSAA on every core and writes an sRGB PNG. Shading here is a plain RGB
// Lambert on the interpolated normal: it shows coverage, depth, clipping and perspective-correct
// attributes at work. Spectral shading lives in spectral/.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/vertex_stage.h"
#include "platform/parallel_render.h"
#include "platform/png_writer.h"
#include "raster/rasterizer.h"

namespace {

using namespace spectrast;

struct Rgb {
  float r, g, b;
};

// Every object merged into one world-space mesh; prim ids index its triangles.
struct World {
  std::vector<glm::vec3> positions, normals;
  std::vector<uint32_t> indices;
  std::vector<glm::vec3> albedo;  // per triangle

  void add(const geometry::Mesh& m, const glm::mat4& model, glm::vec3 colour) {
    const uint32_t base = static_cast<uint32_t>(positions.size());
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      positions.push_back(glm::vec3(model * glm::vec4(m.positions[i], 1)));
      normals.push_back(glm::normalize(normal_matrix * m.normals[i]));
    }
    for (uint32_t i : m.indices) indices.push_back(base + i);
    albedo.insert(albedo.end(), m.triangle_count(), colour);
  }
};

struct LambertShader {
  using Color = Rgb;
  const World* world;
  glm::vec3 to_light;

  Color clear_color() const { return {0.02f, 0.02f, 0.03f}; }
  Color shade(const raster::Fragment& f) const {
    const uint32_t* v = &world->indices[3 * f.prim];
    const glm::vec3 n = f.bary[0] * world->normals[v[0]] + f.bary[1] * world->normals[v[1]] +
                        f.bary[2] * world->normals[v[2]];
    const float len = glm::length(n);
    const float cosine = len > 0 ? glm::max(glm::dot(n / len, to_light), 0.0f) : 0.0f;
    const glm::vec3 c = world->albedo[f.prim] * (0.08f + 0.92f * cosine);
    return {c.r, c.g, c.b};
  }
  Color resolve(const Color* s, int n) const {
    Color sum{0, 0, 0};
    for (int i = 0; i < n; ++i) sum = {sum.r + s[i].r, sum.g + s[i].g, sum.b + s[i].b};
    return {sum.r / n, sum.g / n, sum.b / n};
  }
};

uint8_t to_srgb8(float linear) {
  const float c = linear <= 0 ? 0 : (linear >= 1 ? 1 : linear);
  const float e = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return static_cast<uint8_t>(e * 255.0f + 0.5f);
}

struct Srgb8Target {
  int32_t width;
  std::vector<uint8_t>* pixels;
  void store(int32_t x, int32_t y, const Rgb& c) {
    uint8_t* p = &(*pixels)[(static_cast<size_t>(y) * width + x) * 3];
    p[0] = to_srgb8(c.r);
    p[1] = to_srgb8(c.g);
    p[2] = to_srgb8(c.b);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "out/raster-demo.png";
  raster::RasterConfig config;
  config.width = 960;
  config.height = 540;
  config.samples = 4;
  config.cull = raster::CullMode::kBack;
  config.max_vertices_per_submit = 1u << 20;
  config.max_triangles = 1u << 20;
  config.bin_chunks = 1u << 16;

  World world;
  world.add(geometry::uv_sphere_with_triangles(1.0f, 20000),
            glm::translate(glm::mat4(1), glm::vec3(-1.3f, 0, 0)), {0.85f, 0.55f, 0.20f});
  world.add(
      geometry::torus(0.8f, 0.3f, 96, 48),
      glm::rotate(glm::translate(glm::mat4(1), glm::vec3(1.3f, 0, 0)), 0.9f, glm::vec3(1, 0, 0)),
      {0.25f, 0.55f, 0.85f});
  geometry::Mesh ground;  // a quad reaching behind the camera: exercises near-plane clipping
  ground.positions = {{-40, -1.1f, -40}, {40, -1.1f, -40}, {40, -1.1f, 40}, {-40, -1.1f, 40}};
  ground.normals.assign(4, {0, 1, 0});
  ground.indices = {0, 3, 2, 0, 2, 1};
  world.add(ground, glm::mat4(1), {0.6f, 0.6f, 0.6f});

  geometry::Camera camera;
  camera.eye = {0, 1.2f, 5.0f};
  const glm::mat4 mvp =
      camera.projection(static_cast<float>(config.width) / config.height) * camera.view();
  std::vector<raster::ClipVertex> clip;
  geometry::to_clip(world.positions, mvp, clip);

  std::vector<unsigned char> arena(raster::Rasterizer::arena_bytes(config));
  raster::Rasterizer rasterizer;
  if (const auto error = rasterizer.init(config, arena.data(), arena.size());
      error != raster::ConfigError::kOk) {
    std::fprintf(stderr, "raster-demo: %s\n", raster::to_string(error));
    return 1;
  }
  platform::ThreadPool pool(0);
  platform::TileWorkspaces<Rgb> workspaces(config, pool.size());
  std::vector<uint8_t> pixels(static_cast<size_t>(config.width) * config.height * 3);
  LambertShader shader{&world, glm::normalize(glm::vec3(-0.4f, 0.8f, 0.6f))};
  Srgb8Target target{config.width, &pixels};

  const auto start = std::chrono::steady_clock::now();
  rasterizer.begin_frame();
  rasterizer.submit_clip(clip.data(), static_cast<uint32_t>(clip.size()), world.indices.data(),
                         static_cast<uint32_t>(world.indices.size() / 3), 0);
  const auto binned = std::chrono::steady_clock::now();
  platform::render_frame(rasterizer, pool, workspaces, shader, target);
  const auto done = std::chrono::steady_clock::now();

  if (const std::string error = platform::write_png_rgb8(out, config.width, config.height, pixels);
      !error.empty()) {
    std::fprintf(stderr, "raster-demo: %s\n", error.c_str());
    return 1;
  }
  const raster::FrameStats& s = rasterizer.stats();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::printf("raster-demo: %dx%d, 4x MSAA, %u threads -> %s\n", config.width, config.height,
              pool.size(), out.c_str());
  std::printf("  triangles %u: %u set up, %u culled, %u outside, %u clipped, %u degenerate\n",
              s.submitted, s.setups, s.culled, s.outside, s.clipped, s.degenerate);
  std::printf("  setup+bin %.2f ms, tiles %.2f ms (%u tiles of %dx%d)\n", ms(start, binned),
              ms(binned, done), rasterizer.tile_count(), raster::kTilePx, raster::kTilePx);
  return s.complete() ? 0 : 1;
}
