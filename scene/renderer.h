// Renders a scene: the vertex stage, the tile rasterizer on a thread pool, and the frame plan's
// kernels per covered sample, into the frame buffers the requested outputs need (and no others).
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "platform/thread_pool.h"
#include "raster/rasterizer.h"
#include "scene/parallel_setup.h"
#include "scene/scene.h"
#include "scene/texture_lookup.h"
#include "spectral/fixed/fixed_plan.h"
#include "spectral/output.h"

namespace spectrast::scene {

// kFixed: the exact fixed-point kernels; kFixedMcu: the microcontroller tier (mcu_kernels.h),
// baked mode only. (The 32-bit table-driven tier of spectral/fixed/fast_kernels.h is not a choice
// of its own: it has the microcontroller tier's accuracy and, on x86-64, its speed, and remains
// as that tier's kernel for materials sharper than n = 1024.)
enum class Numeric { kFloat, kFixed, kFixedMcu };
inline bool is_fixed(Numeric n) {
  return n != Numeric::kFloat;
}
inline bool is_baked_only(Numeric n) {
  return n == Numeric::kFixedMcu;
}
inline const char* to_string(Numeric n) {
  switch (n) {
    case Numeric::kFixed:
      return "fixed";
    case Numeric::kFixedMcu:
      return "fixed-mcu";
    case Numeric::kFloat:
      break;
  }
  return "float";
}
inline spectral::fixed::FixedTier fixed_tier(Numeric n) {
  return n == Numeric::kFixedMcu ? spectral::fixed::FixedTier::kMcu
                                 : spectral::fixed::FixedTier::kExact;
}

struct RenderOptions {
  std::optional<spectral::ModeSpec> mode;  // overrides the scene's
  Numeric numeric = Numeric::kFloat;
  unsigned threads = 0;  // 0: every core
  std::optional<int32_t> width, height;
  bool xyz = false;
  bool spectral_channels = false;
  bool depth = false;
  bool primid = false;
  bool specialize = true;
  // The frame for a display: Frame::srgb8 instead of Frame::rgb. Baked float through a
  // perspective camera into an sRGB image encodes each tile's pixels as it resolves them; any
  // other frame is encoded once it is drawn.
  bool srgb8 = false;
};

inline constexpr uint32_t kNoPrimitive = 0xffffffffu;

struct Frame {
  int32_t width = 0, height = 0;
  std::vector<float> rgb;           // linear display RGB, exposure applied, 3 per pixel
  std::vector<uint8_t> srgb8;       // RenderOptions::srgb8: the same as 8-bit sRGB, 3 per pixel
                                    // (rgb is then empty where the tiles encode as they resolve)
  std::vector<int32_t> rgb24;       // --numeric fixed: the same in Q8.24, as the kernels made it
  std::vector<float> xyz;           // absolute XYZ, never adapted, 3 per pixel (when asked)
  std::vector<float> spectral;      // per-pixel radiance per spectral sample (when asked)
  std::vector<double> wavelengths;  // the spectral samples' wavelengths (band centres, lines)
  std::vector<float> depth;         // view depth (screen camera: window z); inf where empty
  std::vector<uint32_t> primid;     // scene triangle that won the pixel, kNoPrimitive where none
  uint64_t saturated_samples = 0;   // --numeric fixed: samples whose Q8.24 output saturated
};

struct StageTimes {
  double transform_ms = 0, setup_ms = 0, raster_ms = 0;
};

// World-space attributes in the fixed path's formats: positions Q16.16, normals Q2.30.
spectral::fixed::Vec3 fixed_position(const glm::vec3& p);
spectral::fixed::Vec3 fixed_normal(const glm::vec3& n);

class Renderer {
 public:
  // Throws SceneError when the options cannot render this scene.
  Renderer(const Scene& scene, const RenderOptions& options);
  ~Renderer();

  // Renders one frame; `progress` (optional) is called from worker threads with tiles done.
  void render(Frame& frame, const std::function<void(uint32_t, uint32_t)>& progress = {});
  // The same frame seen from `eye` (the simulator's --orbit).
  void set_eye(glm::vec3 eye);

  const raster::FrameStats& stats() const { return setup_.stats(); }
  const StageTimes& times() const { return times_; }
  const spectral::FramePlan& plan() const { return *plan_; }
  const spectral::ModeSpec& mode() const { return mode_; }
  const spectral::OutputTransform& output() const { return output_; }
  const spectral::fixed::FixedPlan* fixed_plan() const { return fixed_.get(); }
  const raster::RasterConfig& raster_config() const { return config_; }
  // The scene merged into one mesh, and its clip-space vertices of the last frame.
  const std::vector<raster::ClipVertex>& clip_vertices() const { return clip_; }
  const std::vector<uint32_t>& indices() const { return indices_; }
  const std::vector<glm::vec3>& positions() const { return positions_; }  // world space
  // The matrix render() takes world positions to clip space with (perspective cameras).
  glm::mat4 clip_from_world() const;
  const std::vector<uint32_t>& material_of() const { return material_of_; }
  const std::vector<spectral::fixed::Vec3>& positions_q16() const { return positions_q16_; }
  const std::vector<spectral::fixed::Vec3>& normals_q30() const { return normals_q30_; }
  glm::vec3 eye() const { return eye_; }
  int32_t width() const { return config_.width; }
  int32_t height() const { return config_.height; }
  unsigned threads() const { return pool_->size(); }

 private:
  // The texel responses of the textured materials whose kernels are baked (frame_plan.h).
  void bake_texel_responses();
  // Each textured triangle's texture coordinates and derivatives for this frame's vertices.
  void prepare_texcoords(bool screen, int32_t width, int32_t height);
  template <class Shader, class Target>
  void run(const Shader& shader, Target target,
           const std::function<void(uint32_t, uint32_t)>& progress);

  const Scene& scene_;
  RenderOptions options_;
  spectral::ModeSpec mode_;
  spectral::OutputTransform output_;
  std::unique_ptr<spectral::FramePlan> plan_;
  std::unique_ptr<spectral::fixed::FixedPlan> fixed_;
  // The scene merged into one mesh; prim ids index its triangles.
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec2> uvs_;                         // when some material is textured
  std::vector<shading::TriangleTexcoords> texcoords_;  // per triangle, of textured ones
  std::deque<std::vector<float>> texel_responses_;
  std::vector<spectral::fixed::Vec3> positions_q16_, normals_q30_;  // the fixed path's attributes
  std::vector<uint32_t> indices_, material_of_;
  std::vector<raster::ClipVertex> clip_;
  std::vector<raster::WindowVertex> window_;
  glm::vec3 eye_;
  raster::RasterConfig config_;
  ParallelSetup setup_;
  std::unique_ptr<platform::ThreadPool> pool_;
  std::vector<unsigned char> workspaces_;
  StageTimes times_;
};

}  // namespace spectrast::scene
