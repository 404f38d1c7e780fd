#include "scene/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/tile_renderer.h"
#include "scene/fixed_block_shader.h"
#include "scene/rgb_shader.h"
#include "scene/scene_shader.h"
#include "scene/srgb8_frame.h"

namespace spectrast::scene {
namespace {

using namespace shading;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

raster::RasterConfig make_raster_config(const Scene& s, const RenderOptions& o, uint32_t vertices,
                                        uint32_t triangles) {
  raster::RasterConfig c;
  c.width = o.width.value_or(s.image.width);
  c.height = o.height.value_or(s.image.height);
  c.samples = s.image.samples;
  c.cull = s.camera.type == CameraType::kScreen ? raster::CullMode::kNone : raster::CullMode::kBack;
  raster::size_for_scene(c, vertices, triangles, raster::kTilePx);
  return c;
}

}  // namespace

spectral::fixed::Vec3 fixed_position(const glm::vec3& p) {
  return {spectral::fixed::to_fixed(p.x, 16), spectral::fixed::to_fixed(p.y, 16),
          spectral::fixed::to_fixed(p.z, 16)};
}

spectral::fixed::Vec3 fixed_normal(const glm::vec3& n) {
  return {spectral::fixed::to_fixed(n.x, 30), spectral::fixed::to_fixed(n.y, 30),
          spectral::fixed::to_fixed(n.z, 30)};
}

Renderer::Renderer(const Scene& scene, const RenderOptions& options)
    : scene_(scene),
      options_(options),
      mode_(options.mode.value_or(scene.mode)),
      eye_(scene.camera.eye) {
  if (is_fixed(options.numeric) && mode_.mode == spectral::Mode::kReference) {
    throw SceneError(
        "--numeric fixed runs the sampled and baked modes; reference is double precision");
  }
  if (is_baked_only(options.numeric) && mode_.mode != spectral::Mode::kBaked) {
    throw SceneError(std::string("--numeric ") + to_string(options.numeric) +
                     " runs the baked mode only (--spectral baked)");
  }
  if (options.spectral_channels &&
      (mode_.mode == spectral::Mode::kBaked || is_fixed(options.numeric))) {
    throw SceneError(
        "--spectral-channels needs per-band radiance: use --spectral reference or sampled:N with "
        "--numeric float (baked sums over wavelength before the frame)");
  }
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (scene.materials[m].kd_texture != nullptr && is_fixed(options.numeric)) {
      throw SceneError(scene.path + ": material \"" + scene.material_names[m] +
                       "\" has a texture, which the fixed-point tiers do not take yet: render "
                       "it with --numeric float");
    }
  }
  plan_ = std::make_unique<spectral::FramePlan>();
  const spectral::PlanError e =
      plan_->build(*scene.observer, scene.materials.data(), uint32_t(scene.materials.size()),
                   scene.lights.data(), uint32_t(scene.lights.size()), mode_, options.specialize);
  if (e != spectral::PlanError::kOk) throw SceneError(scene.path + ": " + spectral::to_string(e));
  output_ = spectral::OutputTransform::make(*scene.image.color_space, scene.image.exposure,
                                            scene.image.adapt, scene.scene_white());
  if (is_fixed(options.numeric)) {
    fixed_ = std::make_unique<spectral::fixed::FixedPlan>();
    fixed_->build(*plan_, output_.rgb_from_xyz, 1.0, options.specialize,
                  fixed_tier(options.numeric));
  }
  bool textured = false;
  for (const spectral::Material& m : scene.materials) textured = textured || m.kd_texture;
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const Object& o = scene.objects[k];
    const uint32_t base = uint32_t(positions_.size());
    if (scene.materials[o.material].kd_texture != nullptr && o.mesh.uvs.empty()) {
      throw SceneError(scene.path + ": /objects/" + std::to_string(k) + ": its material \"" +
                       scene.material_names[o.material] +
                       "\" has a texture and its mesh has no texture coordinates");
    }
    if (textured) {
      if (o.mesh.uvs.empty()) {
        uvs_.resize(uvs_.size() + o.mesh.positions.size(), glm::vec2(0));
      } else {
        uvs_.insert(uvs_.end(), o.mesh.uvs.begin(), o.mesh.uvs.end());
      }
    }
    positions_.insert(positions_.end(), o.mesh.positions.begin(), o.mesh.positions.end());
    normals_.insert(normals_.end(), o.mesh.normals.begin(), o.mesh.normals.end());
    for (uint32_t i : o.mesh.indices) indices_.push_back(base + i);
    material_of_.insert(material_of_.end(), o.mesh.triangle_count(), o.material);
  }
  if (fixed_) {
    for (const glm::vec3& p : positions_) positions_q16_.push_back(fixed_position(p));
    for (const glm::vec3& n : normals_) normals_q30_.push_back(fixed_normal(n));
  }
  config_ = make_raster_config(scene, options, uint32_t(positions_.size()),
                               uint32_t(indices_.size() / 3));
  pool_ = std::make_unique<platform::ThreadPool>(options.threads);
  bake_texel_responses();
  const raster::ConfigError ce =
      setup_.init(config_, indices_, uint32_t(positions_.size()), pool_->size());
  if (ce != raster::ConfigError::kOk) throw SceneError(scene.path + ": " + raster::to_string(ce));
}

Renderer::~Renderer() = default;

void Renderer::bake_texel_responses() {
  texel_responses_.clear();
  for (uint32_t m = 0; m < plan_->material_count(); ++m) {
    if (!plan_->needs_texel_responses(m)) continue;
    std::vector<float>& storage = texel_responses_.emplace_back(plan_->texel_response_floats(m));
    const uint32_t texels = plan_->prepared_material(m).kd_texture->shape.texel_count;
    constexpr uint32_t kChunk = 4096;
    pool_->run((texels + kChunk - 1) / kChunk, [&](unsigned, uint32_t chunk) {
      const uint32_t first = chunk * kChunk;
      plan_->bake_texel_responses(m, first, std::min(texels, first + kChunk), storage.data());
    });
    plan_->set_texel_responses(m, storage.data());
  }
}

void Renderer::prepare_texcoords(bool screen, int32_t width, int32_t height) {
  if (uvs_.empty()) return;
  texcoords_.resize(material_of_.size());
  // Pixels to normalised device coordinates (X = 2 x / W - 1, Y = 1 - 2 y / H); the screen
  // camera's window vertices are pixels already.
  const float sx = screen ? 1.0f : 2.0f / float(width), sy = screen ? 1.0f : -2.0f / float(height);
  constexpr uint32_t kChunk = 4096;
  const auto triangles = uint32_t(material_of_.size());
  pool_->run((triangles + kChunk - 1) / kChunk, [&](unsigned, uint32_t chunk) {
    for (uint32_t t = chunk * kChunk; t < std::min(triangles, (chunk + 1) * kChunk); ++t) {
      if (scene_.materials[material_of_[t]].kd_texture == nullptr) continue;
      const uint32_t* v = &indices_[3 * size_t(t)];
      float x[3], y[3], w[3];
      glm::vec2 uv[3];
      for (int k = 0; k < 3; ++k) {
        if (screen) {
          x[k] = window_[v[k]].x, y[k] = window_[v[k]].y, w[k] = 1;
        } else {
          x[k] = clip_[v[k]].x, y[k] = clip_[v[k]].y, w[k] = clip_[v[k]].w;
        }
        uv[k] = uvs_[v[k]];
      }
      texcoords_[t] = shading::triangle_texcoords(x, y, w, uv, sx, sy);
    }
  });
}

void Renderer::set_eye(glm::vec3 eye) {
  eye_ = eye;
}

template <class Shader, class Target>
void Renderer::run(const Shader& shader, Target target,
                   const std::function<void(uint32_t, uint32_t)>& progress) {
  using Color = typename Shader::Color;
  const size_t stride = raster::tile_workspace_bytes<Color>(config_);
  if (workspaces_.size() < stride * pool_->size()) workspaces_.resize(stride * pool_->size());
  std::atomic<uint32_t> done{0};
  const uint32_t total = setup_.first().tile_count();
  pool_->run(total, [&](unsigned worker, uint32_t tile) {
    Target to = target;
    raster::render_tile(setup_.rasterizers(), setup_.count(), tile,
                        workspaces_.data() + stride * worker, shader, to);
    const uint32_t n = ++done;
    if (progress) progress(n, total);
  });
}

glm::mat4 Renderer::clip_from_world() const {
  const Camera& c = scene_.camera;
  const glm::mat4 view = glm::lookAt(eye_, c.target, c.up);
  const glm::mat4 proj =
      glm::perspective(glm::radians(c.fov_y_deg), float(config_.width) / float(config_.height),
                       c.near_plane, c.far_plane);
  return proj * view;
}

void Renderer::render(Frame& frame, const std::function<void(uint32_t, uint32_t)>& progress) {
  const int32_t w = config_.width, h = config_.height;
  const size_t pixels = size_t(w) * h;
  frame.width = w;
  frame.height = h;
  // Every tile stores each of its pixels (tile_renderer.h), so no buffer needs clearing first.
  const bool screen = scene_.camera.type == CameraType::kScreen;
  const bool aovs = options_.xyz || options_.depth || options_.primid;
  // (Sampled materials whose bands' sums are not baked take the plan's one-point kernel inside
  // the block shader.)
  const bool block_shaded = !fixed_ && !options_.spectral_channels && !aovs &&
                            mode_.mode != spectral::Mode::kReference && !screen;
  const bool tiles_encode =
      options_.srgb8 && block_shaded && scene_.image.color_space == &spectral::kSrgb;
  frame.rgb.resize(tiles_encode ? 0 : 3 * pixels);
  frame.srgb8.resize(options_.srgb8 ? 3 * pixels : 0);
  frame.rgb24.resize(fixed_ ? 3 * pixels : 0);
  frame.xyz.resize(options_.xyz ? 3 * pixels : 0);
  frame.depth.resize(options_.depth ? pixels : 0);
  frame.primid.resize(options_.primid ? pixels : 0);
  const uint32_t samples = plan_->sample_count();
  frame.spectral.resize(options_.spectral_channels ? pixels * samples : 0);
  frame.wavelengths.clear();
  for (uint32_t i = 0; i < samples; ++i) frame.wavelengths.push_back(plan_->samples()[i].nm);

  auto t0 = Clock::now();
  if (screen) {
    window_.resize(positions_.size());
    for (size_t i = 0; i < positions_.size(); ++i)
      window_[i] = {positions_[i].x, positions_[i].y, positions_[i].z};
  } else {
    const glm::mat4 vp = clip_from_world();
    clip_.resize(positions_.size());
    for (size_t i = 0; i < positions_.size(); ++i) {
      const glm::vec4 p = vp * glm::vec4(positions_[i], 1);
      clip_[i] = {p.x, p.y, p.z, p.w};
    }
  }
  prepare_texcoords(screen, w, h);
  times_.transform_ms = ms_since(t0);
  t0 = Clock::now();
  if (screen) {
    setup_.submit_window(*pool_, window_.data());
  } else {
    setup_.submit_clip(*pool_, clip_.data());
  }
  times_.setup_ms = ms_since(t0);
  t0 = Clock::now();
  const spectral::fixed::Vec3 eye_q16{spectral::fixed::to_fixed(eye_.x, 16),
                                      spectral::fixed::to_fixed(eye_.y, 16),
                                      spectral::fixed::to_fixed(eye_.z, 16)};
  std::atomic<uint64_t> saturated{0};
  ShadeContext ctx{&positions_,
                   &normals_,
                   &positions_q16_,
                   &normals_q30_,
                   eye_q16,
                   &indices_,
                   &material_of_,
                   plan_.get(),
                   fixed_.get(),
                   output_.rgb_from_xyz.inverse(),
                   output_,
                   eye_,
                   screen,
                   scene_.camera.near_plane,
                   scene_.camera.far_plane,
                   samples,
                   &saturated,
                   &texcoords_};
  if (fixed_ && !aovs && !screen) {
    run(FixedBlockShader{&ctx}, FixedRgbTarget{&frame}, progress);
  } else if (fixed_) {
    run(SceneShader<ShaderOutput::kFixedRgb>{&ctx}, FrameTarget<Pixel>{&frame, samples}, progress);
  } else if (options_.spectral_channels) {
    run(SceneShader<ShaderOutput::kSpectralBands>{&ctx},
        FrameTarget<SpectralPixel>{&frame, samples}, progress);
  } else if (aovs) {
    run(SceneShader<ShaderOutput::kFloatRgb>{&ctx}, FrameTarget<Pixel>{&frame, samples}, progress);
  } else if (block_shaded) {
    RgbBlockShader shader{{{&ctx}}, {}};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) shader.rgb_from_xyz[r][c] = float(output_.rgb_from_xyz.m[r][c]);
    }
    if (tiles_encode) {
      run(shader, Srgb8Target{&frame, &srgb8_encoder()}, progress);
    } else {
      run(shader, RgbTarget{&frame}, progress);
    }
  } else {
    run(RgbShader{{&ctx}}, RgbTarget{&frame}, progress);
  }
  if (options_.srgb8 && !tiles_encode) encode_srgb8(scene_, frame, frame.srgb8.data());
  times_.raster_ms = ms_since(t0);
  frame.saturated_samples = saturated.load();
}

}  // namespace spectrast::scene
