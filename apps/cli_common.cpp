#include "apps/cli_common.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "platform/exr_file.h"
#include "platform/png_writer.h"
#include "scene/srgb8_frame.h"

namespace spectrast::apps {

std::unique_ptr<platform::SpectralLibrary> load_library() {
  const char* dir = std::getenv("SPECTRAST_COLORD_DIR");
  std::string error;
  auto lib = platform::SpectralLibrary::load(dir ? dir : platform::kDefaultColordDir,
                                             platform::default_metals_dir(), &error);
  if (!lib) throw scene::SceneError(error);
  return lib;
}

std::unique_ptr<scene::Scene> load_scene(const std::string& path,
                                         const platform::SpectralLibrary& lib) {
  auto s = scene::load_scene(path, lib);
  for (const std::string& n : s->notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  return s;
}

spectral::ModeSpec parse_mode(const std::string& t) {
  if (t == "reference") return {spectral::Mode::kReference, 0};
  if (t == "baked") return {spectral::Mode::kBaked, 0};
  if (t.rfind("sampled:", 0) == 0) {
    char* end = nullptr;
    const long n = std::strtol(t.c_str() + 8, &end, 10);
    if (end != t.c_str() + 8 && *end == '\0' && n >= 1 && n <= 95)
      return {spectral::Mode::kSampled, uint32_t(n)};
  }
  throw scene::SceneError(
      "--spectral: expected reference, baked or sampled:N with N from 1 to 95, got \"" + t + "\"");
}

scene::Numeric parse_numeric(const std::string& t) {
  if (t == "float") return scene::Numeric::kFloat;
  if (t == "fixed") return scene::Numeric::kFixed;
  if (t == "fixed-mcu") return scene::Numeric::kFixedMcu;
  throw scene::SceneError("--numeric: expected float, fixed or fixed-mcu, got \"" + t + "\"");
}

void parse_aov(const std::string& text, scene::RenderOptions* o) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "depth") {
      o->depth = true;
    } else if (item == "primid") {
      o->primid = true;
    } else if (!item.empty()) {
      throw scene::SceneError("--aov: unknown \"" + item + "\"; expected depth, primid");
    }
  }
}

std::string mode_name(const spectral::ModeSpec& m) {
  switch (m.mode) {
    case spectral::Mode::kReference:
      return "reference";
    case spectral::Mode::kBaked:
      return "baked";
    case spectral::Mode::kSampled:
      return "sampled:" + std::to_string(m.bands);
  }
  return "?";
}

void ProgressBar::update(uint32_t done, uint32_t total) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
    return;
  last_ = now;
  shown_ = true;
  const int width = 40, filled = int(width * uint64_t(done) / std::max<uint32_t>(total, 1));
  std::fprintf(stderr, "\r[%.*s%*s] %3u%%", filled, "########################################",
               width - filled, "", unsigned(100 * uint64_t(done) / std::max<uint32_t>(total, 1)));
  std::fflush(stderr);
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shown_) std::fprintf(stderr, "\r%60s\r", "");
}

std::vector<uint8_t> srgb8(const scene::Scene& scene, const scene::Frame& f) {
  if (!f.srgb8.empty()) return f.srgb8;
  std::vector<uint8_t> out(size_t(f.width) * f.height * 3);
  scene::encode_srgb8(scene, f, out.data());
  return out;
}

std::string write_outputs(const scene::Scene& scene, const scene::Frame& f, const std::string& exr,
                          const std::string& png, bool full_float,
                          const std::map<std::string, std::string>& provenance, std::string* note) {
  platform::ExrImage image;
  image.string_attributes = provenance;
  image.width = f.width;
  image.height = f.height;
  image.chromaticities = scene.image.color_space;
  const size_t pixels = size_t(f.width) * f.height;
  // Half floats end at 65504: a frame beyond it is written in 32-bit float, and said so.
  bool beyond_half = false;
  for (float v : f.rgb) beyond_half = beyond_half || std::fabs(v) > 65504.0f;
  if (beyond_half && !full_float)
    *note = "RGB exceeds the half-float range (65504): wrote 32-bit float RGB";
  const platform::ExrType rgb_type =
      full_float || beyond_half ? platform::ExrType::kFloat : platform::ExrType::kHalf;
  const char* names[3] = {"R", "G", "B"};
  for (int k = 0; k < 3; ++k) {
    platform::ExrChannel c{names[k], rgb_type, std::vector<float>(pixels), {}};
    for (size_t i = 0; i < pixels; ++i) c.values[i] = f.rgb[3 * i + k];
    image.channels.push_back(std::move(c));
  }
  if (!f.xyz.empty()) {
    const char* xyz[3] = {"XYZ.X", "XYZ.Y", "XYZ.Z"};
    for (int k = 0; k < 3; ++k) {
      platform::ExrChannel c{xyz[k], platform::ExrType::kFloat, std::vector<float>(pixels), {}};
      for (size_t i = 0; i < pixels; ++i) c.values[i] = f.xyz[3 * i + k];
      image.channels.push_back(std::move(c));
    }
  }
  if (!f.spectral.empty()) {
    const size_t n = f.wavelengths.size();
    for (size_t b = 0; b < n; ++b) {
      platform::ExrChannel c{platform::spectral_channel_name(f.wavelengths[b]),
                             platform::ExrType::kFloat,
                             std::vector<float>(pixels),
                             {}};
      for (size_t i = 0; i < pixels; ++i) c.values[i] = f.spectral[i * n + b];
      image.channels.push_back(std::move(c));
    }
    image.string_attributes["spectralLayoutVersion"] = "1.0";
    image.string_attributes["emissiveUnits"] = "W.m^-2.sr^-1";
  }
  if (!f.depth.empty()) image.channels.push_back({"Z", platform::ExrType::kFloat, f.depth, {}});
  if (!f.primid.empty())
    image.channels.push_back({"primid", platform::ExrType::kUint, {}, f.primid});
  std::string error = platform::write_exr(exr, image);
  if (!error.empty()) return error;
  if (!png.empty()) error = platform::write_png_rgb8(png, f.width, f.height, srgb8(scene, f));
  return error;
}

namespace {

// MemAvailable of /proc/meminfo in MiB, or -1.
long available_mib() {
  FILE* f = std::fopen("/proc/meminfo", "r");
  if (f == nullptr) return -1;
  char line[256];
  long kib = -1;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::sscanf(line, "MemAvailable: %ld kB", &kib) == 1) break;
  }
  std::fclose(f);
  return kib < 0 ? -1 : kib / 1024;
}

}  // namespace

std::string out_of_memory(const std::string& scene_path) {
  std::string limit = "no address-space limit";
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
    limit = "an address-space limit of " + std::to_string(r.rlim_cur >> 20) + " MiB (ulimit -v)";
  const long available = available_mib();
  return scene_path + ": out of memory while rendering (" + limit + "; the machine has " +
         (available < 0 ? std::string("an unknown amount") : std::to_string(available) + " MiB") +
         " available): render fewer pixels or samples, or a simpler mesh (docs/performance.md "
         "states what large frames take); nothing was written";
}

std::vector<std::string> fixed_range_notes(const scene::Renderer& renderer,
                                           const scene::Frame& frame) {
  std::vector<std::string> notes;
  const spectral::fixed::FixedPlan* plan = renderer.fixed_plan();
  if (plan == nullptr) return notes;
  char text[256];
  if (plan->range_shift() > 0) {
    std::snprintf(text, sizeof text,
                  "the scene's colour coefficients pass Q8.24's 128: prepared at 2^-%d and each "
                  "output scaled back, saturating (resolution 2^%d of Q8.24's)",
                  plan->range_shift(), plan->range_shift());
    notes.emplace_back(text);
  }
  if (frame.saturated_samples > 0) {
    std::snprintf(text, sizeof text,
                  "%llu samples saturated the fixed-point range [-128, 128) in some channel "
                  "(lower the irradiance or the exposure, or render --numeric float)",
                  static_cast<unsigned long long>(frame.saturated_samples));
    notes.emplace_back(text);
  }
  return notes;
}

}  // namespace spectrast::apps
