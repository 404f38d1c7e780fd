#include "scene/renderer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/tile_renderer.h"
#include "spectral/fixed/interpolate.h"

namespace spectrast::scene {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct Pixel {
  int32_t rgb24[3];  // fixed path only
  float rgb[3];
  float xyz[3];
  float depth;
  uint32_t prim;
};
struct SpectralPixel : Pixel {
  float radiance[spectral::kMaxSamples];
};

// Everything a shader reads, shared by the four shader variants.
struct ShadeContext {
  const std::vector<glm::vec3>* positions;
  const std::vector<glm::vec3>* normals;
  const std::vector<spectral::fixed::Vec3>* positions_q16;
  const std::vector<spectral::fixed::Vec3>* normals_q30;
  spectral::fixed::Vec3 eye_q16;
  const std::vector<uint32_t>* indices;
  const std::vector<uint32_t>* material_of;
  const spectral::FramePlan* plan;
  const spectral::fixed::FixedPlan* fixed;
  spectral::Mat3 xyz_from_rgb;
  spectral::OutputTransform output;
  glm::vec3 eye;
  bool screen;
  float near_plane, far_plane;
  uint32_t sample_count;
};

template <bool kSpectral, bool kFixed>
struct SceneShader {
  using Color = std::conditional_t<kSpectral, SpectralPixel, Pixel>;
  const ShadeContext* ctx;

  Color clear_color() const {
    Color c{};
    c.depth = std::numeric_limits<float>::infinity();
    c.prim = kNoPrimitive;
    return c;
  }

  Color shade(const raster::Fragment& f) const {
    const ShadeContext& x = *ctx;
    const uint32_t* v = &(*x.indices)[3 * size_t(f.prim)];
    if constexpr (kFixed) {
      if (!x.screen) return shade_fixed(f, v);
    }
    const glm::vec3 p = f.bary[0] * (*x.positions)[v[0]] + f.bary[1] * (*x.positions)[v[1]] +
                        f.bary[2] * (*x.positions)[v[2]];
    glm::vec3 n = f.bary[0] * (*x.normals)[v[0]] + f.bary[1] * (*x.normals)[v[1]] +
                  f.bary[2] * (*x.normals)[v[2]];
    glm::vec3 eye = x.eye;
    if (x.screen) {  // orthographic view along +z: surfaces face the viewer
      eye = p - glm::vec3(0, 0, 1000);
      if (n.z > 0) n = -n;
    }
    const spectral::ShadingInput<float> in{{p.x, p.y, p.z}, {n.x, n.y, n.z}, {eye.x, eye.y, eye.z}};
    const uint32_t m = (*x.material_of)[f.prim];
    Color c{};
    spectral::Xyz xyz, rgb;
    if constexpr (kFixed) {
      const spectral::fixed::Rgb24 q = x.fixed->shade(m, spectral::fixed::to_fixed(in));
      c.rgb24[0] = q.r, c.rgb24[1] = q.g, c.rgb24[2] = q.b;
      rgb = {spectral::fixed::from_fixed(q.r, 24), spectral::fixed::from_fixed(q.g, 24),
             spectral::fixed::from_fixed(q.b, 24)};
      xyz = x.xyz_from_rgb * rgb;
    } else if constexpr (kSpectral) {
      xyz = x.plan->shade_radiance(m, in, c.radiance);
      rgb = x.output.rgb(xyz);
    } else {
      xyz = x.plan->shade(m, in);
      rgb = x.output.rgb(xyz);
    }
    c.rgb[0] = float(rgb.x);
    c.rgb[1] = float(rgb.y);
    c.rgb[2] = float(rgb.z);
    c.xyz[0] = float(xyz.x);
    c.xyz[1] = float(xyz.y);
    c.xyz[2] = float(xyz.z);
    // View depth from window z of the zero-to-one perspective: d = n f / (f - z (f - n)).
    c.depth = x.screen ? f.depth
                       : x.near_plane * x.far_plane /
                             (x.far_plane - f.depth * (x.far_plane - x.near_plane));
    c.prim = f.prim;
    return c;
  }

  // The fixed path interpolates in integers (fixed/interpolate.h), exactly as firmware does.
  Color shade_fixed(const raster::Fragment& f, const uint32_t* v) const {
    namespace fx = spectral::fixed;
    const ShadeContext& x = *ctx;
    int32_t w[3];
    fx::bary_q30(f.bary, w);
    const fx::ShadingInput in{
        fx::interpolate(w, (*x.positions_q16)[v[0]], (*x.positions_q16)[v[1]],
                        (*x.positions_q16)[v[2]]),
        fx::interpolate(w, (*x.normals_q30)[v[0]], (*x.normals_q30)[v[1]], (*x.normals_q30)[v[2]]),
        x.eye_q16};
    const fx::Rgb24 q = x.fixed->shade((*x.material_of)[f.prim], in);
    Color c{};
    c.rgb24[0] = q.r, c.rgb24[1] = q.g, c.rgb24[2] = q.b;
    const spectral::Xyz rgb{fx::from_fixed(q.r, 24), fx::from_fixed(q.g, 24),
                            fx::from_fixed(q.b, 24)};
    const spectral::Xyz xyz = x.xyz_from_rgb * rgb;
    const double vals[6] = {rgb.x, rgb.y, rgb.z, xyz.x, xyz.y, xyz.z};
    for (int k = 0; k < 3; ++k) {
      c.rgb[k] = float(vals[k]);
      c.xyz[k] = float(vals[3 + k]);
    }
    c.depth = x.near_plane * x.far_plane / (x.far_plane - f.depth * (x.far_plane - x.near_plane));
    c.prim = f.prim;
    return c;
  }

  Color resolve(const Color* s, int count) const {
    Color r = s[0];
    int64_t q[3] = {s[0].rgb24[0], s[0].rgb24[1], s[0].rgb24[2]};
    for (int i = 1; i < count; ++i) {
      for (int k = 0; k < 3; ++k) {
        q[k] += s[i].rgb24[k];
        r.rgb[k] += s[i].rgb[k];
        r.xyz[k] += s[i].xyz[k];
      }
      if constexpr (kSpectral) {
        for (uint32_t b = 0; b < ctx->sample_count; ++b) r.radiance[b] += s[i].radiance[b];
      }
      if (s[i].depth < r.depth) {  // AOVs from the nearest sample
        r.depth = s[i].depth;
        r.prim = s[i].prim;
      }
    }
    for (int k = 0; k < 3; ++k)
      r.rgb24[k] = int32_t(q[k] / count);  // integer mean, as firmware does
    const float inv = 1.0f / float(count);
    for (int k = 0; k < 3; ++k) {
      r.rgb[k] *= inv;
      r.xyz[k] *= inv;
    }
    if constexpr (kSpectral) {
      for (uint32_t b = 0; b < ctx->sample_count; ++b) r.radiance[b] *= inv;
    }
    return r;
  }
};

// The colour alone, when the frame asks for no AOV: a quarter of Pixel's bytes to clear, shade
// into and resolve per sample.
struct RgbPixel {
  float rgb[3];
};

// Float shading of the colour alone, one fragment at a time.
struct RgbShader {
  using Color = RgbPixel;
  using Full = SceneShader<false, false>;
  Full full;

  Color clear_color() const { return {{0, 0, 0}}; }
  Color shade(const raster::Fragment& f) const {
    const typename Full::Color c = full.shade(f);
    return {{c.rgb[0], c.rgb[1], c.rgb[2]}};
  }
  Color resolve(const Color* s, int count) const {
    Color r = s[0];
    for (int i = 1; i < count; ++i) {
      for (int k = 0; k < 3; ++k) r.rgb[k] += s[i].rgb[k];
    }
    const float inv = 1.0f / float(count);
    for (float& v : r.rgb) v *= inv;
    return r;
  }
};

// Baked float, perspective camera: a block of one triangle's fragments at once, through the
// frame plan's block kernels (bake_block.h), which the compiler vectorises.
struct RgbBlockShader : RgbShader {
  float rgb_from_xyz[3][3];  // the output transform, in the block path's precision

  void shade_block(const raster::Fragment* f, int n, Color* out) const {
    static_assert(raster::kFragmentBlock <= spectral::kShadingBlock);
    const ShadeContext& x = *full.ctx;
    spectral::ShadingBlock in;
    in.count = n;
    in.ex = x.eye.x, in.ey = x.eye.y, in.ez = x.eye.z;
    const uint32_t* v = &(*x.indices)[3 * size_t(f[0].prim)];  // one triangle per block
    const glm::vec3* p = x.positions->data();
    const glm::vec3* nv = x.normals->data();
    for (int i = 0; i < n; ++i) {
      const float* b = f[i].bary;
      in.px[i] = b[0] * p[v[0]].x + b[1] * p[v[1]].x + b[2] * p[v[2]].x;
      in.py[i] = b[0] * p[v[0]].y + b[1] * p[v[1]].y + b[2] * p[v[2]].y;
      in.pz[i] = b[0] * p[v[0]].z + b[1] * p[v[1]].z + b[2] * p[v[2]].z;
      in.nx[i] = b[0] * nv[v[0]].x + b[1] * nv[v[1]].x + b[2] * nv[v[2]].x;
      in.ny[i] = b[0] * nv[v[0]].y + b[1] * nv[v[1]].y + b[2] * nv[v[2]].y;
      in.nz[i] = b[0] * nv[v[0]].z + b[1] * nv[v[1]].z + b[2] * nv[v[2]].z;
    }
    spectral::XyzBlock xyz;
    x.plan->shade_block((*x.material_of)[f[0].prim], in, &xyz);
    const float(*m)[3] = rgb_from_xyz;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k)
        out[i].rgb[k] = m[k][0] * xyz.x[i] + m[k][1] * xyz.y[i] + m[k][2] * xyz.z[i];
    }
  }
};

struct RgbTarget {
  Frame* frame;
  void store(int32_t x, int32_t y, const RgbPixel& c) {
    float* to = &frame->rgb[3 * (size_t(y) * frame->width + x)];
    to[0] = c.rgb[0], to[1] = c.rgb[1], to[2] = c.rgb[2];
  }
  // RgbPixel is the frame's own layout: a tile row is one copy.
  void store_row(int32_t x, int32_t y, const RgbPixel* c, int32_t n) {
    static_assert(sizeof(RgbPixel) == 3 * sizeof(float));
    std::memcpy(&frame->rgb[3 * (size_t(y) * frame->width + x)], c, size_t(n) * sizeof(RgbPixel));
  }
};

template <class Color>
struct FrameTarget {
  Frame* frame;
  uint32_t sample_count;
  void store(int32_t x, int32_t y, const Color& c) {
    const size_t i = size_t(y) * frame->width + x;
    for (int k = 0; k < 3; ++k) frame->rgb[3 * i + k] = c.rgb[k];
    if (!frame->rgb24.empty()) {
      for (int k = 0; k < 3; ++k) frame->rgb24[3 * i + k] = c.rgb24[k];
    }
    if (!frame->xyz.empty()) {
      for (int k = 0; k < 3; ++k) frame->xyz[3 * i + k] = c.xyz[k];
    }
    if (!frame->depth.empty()) frame->depth[i] = c.depth;
    if (!frame->primid.empty()) frame->primid[i] = c.prim;
    if constexpr (std::is_same_v<Color, SpectralPixel>) {
      for (uint32_t b = 0; b < sample_count; ++b)
        frame->spectral[i * sample_count + b] = c.radiance[b];
    }
  }
};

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
  if (options.numeric == Numeric::kFixed && mode_.mode == spectral::Mode::kReference) {
    throw SceneError(
        "--numeric fixed runs the sampled and baked modes; reference is double precision");
  }
  if (options.spectral_channels &&
      (mode_.mode == spectral::Mode::kBaked || options.numeric == Numeric::kFixed)) {
    throw SceneError(
        "--spectral-channels needs per-band radiance: use --spectral reference or sampled:N with "
        "--numeric float (baked sums over wavelength before the frame)");
  }
  plan_ = std::make_unique<spectral::FramePlan>();
  const spectral::PlanError e =
      plan_->build(*scene.observer, scene.materials.data(), uint32_t(scene.materials.size()),
                   scene.lights.data(), uint32_t(scene.lights.size()), mode_, options.specialize);
  if (e != spectral::PlanError::kOk) throw SceneError(scene.path + ": " + spectral::to_string(e));
  output_ = spectral::OutputTransform::make(*scene.image.color_space, scene.image.exposure,
                                            scene.image.adapt, scene.scene_white());
  if (options.numeric == Numeric::kFixed) {
    fixed_ = std::make_unique<spectral::fixed::FixedPlan>();
    fixed_->build(*plan_, output_.rgb_from_xyz, 1.0, options.specialize);
  }
  for (const Object& o : scene.objects) {
    const uint32_t base = uint32_t(positions_.size());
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
  arena_.resize(raster::Rasterizer::arena_bytes(config_));
  const raster::ConfigError ce = rasterizer_.init(config_, arena_.data(), arena_.size());
  if (ce != raster::ConfigError::kOk) throw SceneError(scene.path + ": " + raster::to_string(ce));
  pool_ = std::make_unique<platform::ThreadPool>(options.threads);
}

Renderer::~Renderer() = default;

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
  const uint32_t total = rasterizer_.tile_count();
  pool_->run(total, [&](unsigned worker, uint32_t tile) {
    Target to = target;
    raster::render_tile(rasterizer_, tile, workspaces_.data() + stride * worker, shader, to);
    const uint32_t n = ++done;
    if (progress) progress(n, total);
  });
}

void Renderer::render(Frame& frame, const std::function<void(uint32_t, uint32_t)>& progress) {
  const int32_t w = config_.width, h = config_.height;
  const size_t pixels = size_t(w) * h;
  frame.width = w;
  frame.height = h;
  // Every tile stores each of its pixels (tile_renderer.h), so no buffer needs clearing first.
  frame.rgb.resize(3 * pixels);
  frame.rgb24.resize(fixed_ ? 3 * pixels : 0);
  frame.xyz.resize(options_.xyz ? 3 * pixels : 0);
  frame.depth.resize(options_.depth ? pixels : 0);
  frame.primid.resize(options_.primid ? pixels : 0);
  const uint32_t samples = plan_->sample_count();
  frame.spectral.resize(options_.spectral_channels ? pixels * samples : 0);
  frame.wavelengths.clear();
  for (uint32_t i = 0; i < samples; ++i) frame.wavelengths.push_back(plan_->samples()[i].nm);

  auto t0 = Clock::now();
  const uint32_t triangles = uint32_t(indices_.size() / 3);
  const bool screen = scene_.camera.type == CameraType::kScreen;
  if (screen) {
    window_.resize(positions_.size());
    for (size_t i = 0; i < positions_.size(); ++i)
      window_[i] = {positions_[i].x, positions_[i].y, positions_[i].z};
  } else {
    const Camera& c = scene_.camera;
    const glm::mat4 view = glm::lookAt(eye_, c.target, c.up);
    const glm::mat4 proj =
        glm::perspective(glm::radians(c.fov_y_deg), float(w) / float(h), c.near_plane, c.far_plane);
    const glm::mat4 vp = proj * view;
    clip_.resize(positions_.size());
    for (size_t i = 0; i < positions_.size(); ++i) {
      const glm::vec4 p = vp * glm::vec4(positions_[i], 1);
      clip_[i] = {p.x, p.y, p.z, p.w};
    }
  }
  times_.transform_ms = ms_since(t0);
  t0 = Clock::now();
  // A frame that does not fit the arena is reported by the rasterizer; on a host the answer is a
  // bigger arena and the same frame again.
  for (int attempt = 0;; ++attempt) {
    rasterizer_.begin_frame();
    if (screen) {
      rasterizer_.submit_window(window_.data(), uint32_t(window_.size()), indices_.data(),
                                triangles, 0);
    } else {
      rasterizer_.submit_clip(clip_.data(), uint32_t(clip_.size()), indices_.data(), triangles, 0);
    }
    if (rasterizer_.stats().complete() || attempt == 4) break;
    config_.bin_chunks *= 4;
    config_.max_triangles *= 2;
    config_.max_clipped *= 4;
    arena_.assign(raster::Rasterizer::arena_bytes(config_), 0);
    rasterizer_.init(config_, arena_.data(), arena_.size());
  }
  times_.setup_ms = ms_since(t0);
  t0 = Clock::now();
  const spectral::fixed::Vec3 eye_q16{spectral::fixed::to_fixed(eye_.x, 16),
                                      spectral::fixed::to_fixed(eye_.y, 16),
                                      spectral::fixed::to_fixed(eye_.z, 16)};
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
                   samples};
  const bool aovs = options_.xyz || options_.depth || options_.primid;
  if (fixed_) {
    run(SceneShader<false, true>{&ctx}, FrameTarget<Pixel>{&frame, samples}, progress);
  } else if (options_.spectral_channels) {
    run(SceneShader<true, false>{&ctx}, FrameTarget<SpectralPixel>{&frame, samples}, progress);
  } else if (aovs) {
    run(SceneShader<false, false>{&ctx}, FrameTarget<Pixel>{&frame, samples}, progress);
  } else if (mode_.mode == spectral::Mode::kBaked && !screen) {
    RgbBlockShader shader{{{&ctx}}, {}};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) shader.rgb_from_xyz[r][c] = float(output_.rgb_from_xyz.m[r][c]);
    }
    run(shader, RgbTarget{&frame}, progress);
  } else {
    run(RgbShader{{&ctx}}, RgbTarget{&frame}, progress);
  }
  times_.raster_ms = ms_since(t0);
}

}  // namespace spectrast::scene
