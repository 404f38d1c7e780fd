// spectrast: render a scene to OpenEXR (and an sRGB PNG preview).
//   spectrast render SCENE.json -o OUT.exr [--png OUT.png] [--spectral MODE] [--numeric N] ...
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_common.h"
#include "apps/command_line.h"
#include "platform/atomic_file.h"
#include "platform/child_process.h"
#include "platform/exr_file.h"
#include "platform/install_paths.h"
#include "platform/plan_report.h"
#include "platform/png_writer.h"
#include "scene/renderer.h"
#include "spectrast_version.h"
#include "verify/accuracy_report.h"
#include "verify/frame_error.h"
#include "verify/stability.h"

namespace {

using namespace spectrast;

struct RenderArgs {
  std::string scene, exr, png, spectral, numeric = "float", aov;
  int width = 0, height = 0, repeat = 0;
  unsigned threads = 0;
  bool xyz = false, spectral_channels = false, explain = false, quiet = false, full_float = false;
  bool no_specialize = false;
  bool error_vs_reference = false;
  bool repeat_srgb8 = false;
};

int render_command(const RenderArgs& a) {
  const auto lib = apps::load_library();
  auto scene = apps::load_scene(a.scene, *lib);
  scene::RenderOptions o;
  if (!a.spectral.empty()) o.mode = apps::parse_mode(a.spectral);
  o.numeric = apps::parse_numeric(a.numeric);
  o.threads = a.threads;
  if (a.width > 0) o.width = a.width;
  if (a.height > 0) o.height = a.height;
  o.xyz = a.xyz;
  o.spectral_channels = a.spectral_channels;
  apps::parse_aov(a.aov, &o);
  o.specialize = !a.no_specialize;
  if (a.error_vs_reference) o.xyz = o.primid = true;

  const auto t0 = std::chrono::steady_clock::now();
  scene::Renderer renderer(*scene, o);
  const double plan_ms = apps::ms_since(t0);
  if (a.explain) {
    std::printf("%s", platform::explain_plan(renderer.plan(), scene->material_names).c_str());
  }
  scene::Frame frame;
  apps::ProgressBar bar(!a.quiet && isatty(STDERR_FILENO));
  renderer.render(frame, [&](uint32_t done, uint32_t total) { bar.update(done, total); });
  bar.finish();
  std::vector<double> repeats;
  {
    // --repeat-srgb8: the repeated frames as a display takes them (RenderOptions::srgb8), from a
    // renderer of their own; the first frame stays the float one the outputs are written from.
    std::unique_ptr<scene::Renderer> display;
    if (a.repeat_srgb8 && a.repeat > 0) {
      scene::RenderOptions d = o;
      d.srgb8 = true;
      display = std::make_unique<scene::Renderer>(*scene, d);
    }
    scene::Renderer& repeated = display ? *display : renderer;
    scene::Frame repeat_frame;
    for (int i = 0; i < a.repeat; ++i) {
      const auto r0 = std::chrono::steady_clock::now();
      repeated.render(repeat_frame);
      repeats.push_back(apps::ms_since(r0));
    }
  }

  const auto w0 = std::chrono::steady_clock::now();
  std::string note;
  std::error_code ec;
  const std::map<std::string, std::string> provenance = {
      {"software", std::string("spectrast ") + SPECTRAST_VERSION + " (" + SPECTRAST_REVISION + ")"},
      {"spectrastScene", std::filesystem::absolute(a.scene, ec).string()},
      {"spectrastSpectralMode", apps::mode_name(renderer.mode())},
      {"spectrastNumeric", a.numeric},
  };
  const std::string error =
      apps::write_outputs(*scene, frame, a.exr, a.png, a.full_float, provenance, &note);
  if (!error.empty()) throw scene::SceneError(error);
  const double write_ms = apps::ms_since(w0);

  if (!a.quiet) {
    const raster::FrameStats& s = renderer.stats();
    std::printf(
        "rendered %s: %dx%d, %u triangles (%u drawn, %u culled, %u outside, %u clipped), %s, %s, "
        "%u threads\n",
        a.scene.c_str(), frame.width, frame.height, s.submitted, s.drawn, s.culled, s.outside,
        s.clipped, apps::mode_name(renderer.mode()).c_str(), a.numeric.c_str(), renderer.threads());
    const scene::StageTimes& t = renderer.times();
    std::printf(
        "  plan %.2f ms, vertex %.2f ms, setup+bin %.2f ms, raster+shade %.2f ms, write %.2f ms\n",
        plan_ms, t.transform_ms, t.setup_ms, t.raster_ms, write_ms);
    if (!note.empty()) std::printf("  note: %s\n", note.c_str());
    for (const std::string& n : apps::fixed_range_notes(renderer, frame))
      std::printf("  note: %s\n", n.c_str());
    std::printf("  wrote %s%s%s\n", a.exr.c_str(), a.png.empty() ? "" : " and ", a.png.c_str());
  }
  if (a.error_vs_reference) {
    scene::RenderOptions ro = o;
    ro.mode = spectral::ModeSpec{spectral::Mode::kReference, 0};
    ro.numeric = scene::Numeric::kFloat;
    ro.spectral_channels = false;
    const auto r0 = std::chrono::steady_clock::now();
    scene::Renderer reference(*scene, ro);
    scene::Frame truth;
    reference.render(truth);
    const double ref_ms = apps::ms_since(r0);
    const verify::FrameError e = verify::frame_error(*scene, frame, truth);
    std::printf(
        "error against reference: CIEDE2000 mean %.4f, p95 %.4f, max %.4f; XYZ relative %.2e "
        "(%zu pixels; %s frame %.2f ms, reference %.2f ms)\n",
        e.mean_de, e.p95_de, e.max_de, e.xyz_rel, e.pixels,
        apps::mode_name(renderer.mode()).c_str(),
        renderer.times().transform_ms + renderer.times().setup_ms + renderer.times().raster_ms,
        ref_ms);
  }
  if (!repeats.empty()) {
    std::sort(repeats.begin(), repeats.end());
    std::printf("frame median: %.3f ms (min %.3f, max %.3f, %zu frames%s)\n",
                repeats[repeats.size() / 2], repeats.front(), repeats.back(), repeats.size(),
                a.repeat_srgb8 ? ", each as 8-bit sRGB" : "");
  }
  return 0;
}

struct ReportArgs {
  std::vector<std::string> scenes;  // empty: the bundled accuracy scenes
  std::string out;
  bool quick = false;
  int repeats = 5, width = 160, height = 120;
};

int report_command(const ReportArgs& a) {
  const auto lib = apps::load_library();
  verify::ReportConfig cfg;
  const std::string dir = platform::data_dir() + "/scenes/accuracy/";
  for (const char* s : {"tcs-d65", "tcs-a", "tcs-f2", "tcs-f11", "metals", "lasers",
                        "blackbody-1000", "blackbody-2700", "blackbody-6500", "blackbody-20000",
                        "phong-shininess", "blinn-shininess"}) {
    cfg.scenes.push_back(dir + s + ".json");
  }
  if (a.quick) {
    cfg.scenes = {dir + "tcs-d65.json", dir + "lasers.json", dir + "metals.json"};
    cfg.bands = {2, 4, 8, 16, 32};
  }
  if (!a.scenes.empty()) cfg.scenes = a.scenes;
  cfg.repeats = a.repeats;
  cfg.width = a.width;
  cfg.height = a.height;
  std::filesystem::create_directories(a.out);
  apps::ProgressBar bar(isatty(STDERR_FILENO));
  const auto rows = verify::run_report(
      cfg, *lib, [&](size_t done, size_t total) { bar.update(uint32_t(done), uint32_t(total)); });
  bar.finish();
  for (const auto& [name, text] :
       {std::pair{std::string("report.csv"), verify::to_csv(rows)},
        std::pair{std::string("report.md"), verify::to_markdown(rows, cfg)}}) {
    const std::string path = a.out + "/" + name;
    const std::string e =
        platform::write_atomically(path, [&](const std::string& temp) -> std::string {
          FILE* f = std::fopen(temp.c_str(), "w");
          if (!f) return "cannot open for writing";
          std::fputs(text.c_str(), f);
          return std::fclose(f) == 0 ? "" : "cannot close";
        });
    if (!e.empty()) throw scene::SceneError(e);
  }
  // The plot script by its argument vector: no shell reads the output folder's name.
  const std::string e = platform::run_program(
      {"/usr/bin/python3", platform::data_dir() + "/scripts/plot_report.py", a.out}, 600);
  if (!e.empty()) throw scene::SceneError("plotting " + a.out + ": " + e);
  std::printf(
      "report: %zu configurations of %zu scenes -> %s/report.md, report.csv and one plot per "
      "scene\n",
      rows.size(), cfg.scenes.size(), a.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"spectrast: a spectral software rasterizer"};
  app.set_version_flag(
      "--version", std::string("spectrast ") + SPECTRAST_VERSION + " (" + SPECTRAST_REVISION + ")");
  app.require_subcommand(1);
  RenderArgs r;
  CLI::App* render =
      app.add_subcommand("render", "Render a scene to OpenEXR (and an sRGB PNG preview)");
  render->add_option("scene", r.scene, "Scene file (JSON, docs/scene-format.md)")->required();
  render->add_option("-o,--output", r.exr, "OpenEXR file to write")->required();
  render->add_option("--png", r.png, "Also write an 8-bit sRGB preview");
  render->add_option("--width", r.width, "Override the scene's image width")
      ->check(CLI::Range(1, 4096));
  render->add_option("--height", r.height, "Override the scene's image height")
      ->check(CLI::Range(1, 4096));
  render->add_option("--spectral", r.spectral, "reference | baked | sampled:N (N = 1..95)");
  render
      ->add_option("--numeric", r.numeric,
                   "float | fixed | fixed-mcu (32-bit "
                   "high-word products, baked)")
      ->check(CLI::IsMember({"float", "fixed", "fixed-mcu"}));
  render->add_option("--threads", r.threads, "Worker threads (0: every core)");
  render->add_flag("--xyz", r.xyz,
                   "Add a float XYZ layer (XYZ.X, XYZ.Y, XYZ.Z; absolute, unadapted)");
  render->add_flag("--spectral-channels", r.spectral_channels,
                   "Add one float channel per band (S0.<nm>nm)");
  render->add_option("--aov", r.aov, "Extra channels: depth,primid");
  render->add_flag("--float", r.full_float, "32-bit float RGB instead of half");
  render->add_flag("--explain", r.explain, "Print the frame plan and what it left out");
  render->add_flag("--no-specialize", r.no_specialize,
                   "Run every material through the general kernel");
  render
      ->add_option("--repeat", r.repeat,
                   "Render N more times after the first and print the frame median")
      ->check(CLI::Range(0, 100000));
  render->add_flag("--repeat-srgb8", r.repeat_srgb8,
                   "Render the repeated frames as 8-bit sRGB, as a display takes them");
  render->add_flag("--error-vs-reference", r.error_vs_reference,
                   "Also render the reference and print the CIEDE2000 against it");
  render->add_flag("--quiet", r.quiet, "Print nothing but errors");
  ReportArgs rep;
  CLI::App* report = app.add_subcommand(
      "report", "Error against run time of every fast mode on the accuracy scenes");
  report
      ->add_option("scenes", rep.scenes,
                   "Scene files to report on (default: the bundled accuracy scenes)")
      ->check(CLI::ExistingFile);
  report->add_option("--out", rep.out, "Folder for report.csv, report.md and the plots")
      ->required();
  report->add_flag("--quick", rep.quick, "A few scenes and band counts only");
  report->add_option("--repeats", rep.repeats, "Timed frames per configuration")
      ->check(CLI::Range(1, 1000));
  report->add_option("--width", rep.width, "Frame width")->check(CLI::Range(8, 4096));
  report->add_option("--height", rep.height, "Frame height")->check(CLI::Range(8, 4096));
  CLI::App* stability = app.add_subcommand(
      "stability", "Run every stiff and extreme case and print whether it holds");
  if (const auto code = apps::parse_command_line(app, argc, argv)) return *code;
  try {
    if (stability->parsed()) {
      const auto lib = apps::load_library();
      const auto cases = verify::run_stability(*lib);
      std::printf("%s", verify::stability_table(cases).c_str());
      size_t held = 0;
      for (const auto& c : cases) held += c.holds;
      std::printf("%zu of %zu cases hold\n", held, cases.size());
      return held == cases.size() ? 0 : 1;
    }
    if (render->parsed()) {
      try {
        return render_command(r);
      } catch (const std::bad_alloc&) {
        throw scene::SceneError(apps::out_of_memory(r.scene));
      }
    }
    if (report->parsed()) return report_command(rep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectrast: %s\n", e.what());
    return 1;
  }
  return 0;
}
