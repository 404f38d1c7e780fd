// What the command-line programs share: option parsing into render options, the spectral
// library, the progress bar, and writing a frame's outputs.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "platform/spectral_data.h"
#include "scene/renderer.h"

namespace spectrast::apps {

std::unique_ptr<platform::SpectralLibrary> load_library();  // throws SceneError
// scene::load_scene, with the scene's notes (what its files hold and it does not draw) printed
// to stderr, one "note:" line each.
std::unique_ptr<scene::Scene> load_scene(const std::string& path,
                                         const platform::SpectralLibrary& lib);
spectral::ModeSpec parse_mode(const std::string& text);  // "reference", "baked", "sampled:N"
scene::Numeric parse_numeric(const std::string& text);
void parse_aov(const std::string& text, scene::RenderOptions* options);
std::string mode_name(const spectral::ModeSpec& mode);

inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// A bar on stderr for renders longer than a second, when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled)
      : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  void update(uint32_t done, uint32_t total);
  void finish();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
  std::mutex mutex_;
};

// EXR (always) and PNG (when png is not empty). `note` says what was adapted (half overflow).
// `provenance` becomes string attributes of the EXR: how it was made, so a file found later can
// be made again.
std::string write_outputs(const scene::Scene& scene, const scene::Frame& frame,
                          const std::string& exr, const std::string& png, bool full_float,
                          const std::map<std::string, std::string>& provenance, std::string* note);

// What the fixed-point path adapted or lost in this frame, one sentence each (none for float):
// coefficients scaled to fit Q8.24 (spectral/fixed/prepare.h), samples that saturated.
std::vector<std::string> fixed_range_notes(const scene::Renderer& renderer,
                                           const scene::Frame& frame);

// The error for a frame that did not get the memory it needed (std::bad_alloc while rendering
// `scene_path`): what this process may use and what the machine has, and what to do.
std::string out_of_memory(const std::string& scene_path);

// 8-bit sRGB of a frame's linear display RGB (converted to sRGB primaries when they differ).
// (Frame::srgb8 itself when the renderer made it.)
std::vector<uint8_t> srgb8(const scene::Scene& scene, const scene::Frame& frame);

}  // namespace spectrast::apps
