#include "verify/accuracy_report.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>

namespace spectrast::verify {

using scene::Frame;
using scene::Renderer;
using scene::RenderOptions;
namespace {

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  return s.substr(0, s.find_last_of('.'));
}

double median_ms(Renderer& r, Frame& f, int repeats) {
  r.render(f);  // warm-up (and the frame compared)
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    r.render(f);
    t.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t.empty() ? 0 : t[t.size() / 2];
}

}  // namespace

std::string ReportRow::config() const {
  std::string c = mode == "sampled" ? "sampled:" + std::to_string(bands) : mode;
  return c + " " + to_string(numeric);
}

std::vector<ReportRow> run_report(const ReportConfig& cfg, const platform::SpectralLibrary& lib,
                                  const std::function<void(size_t, size_t)>& progress) {
  struct Job {
    spectral::ModeSpec mode;
    Numeric numeric;
  };
  std::vector<Job> jobs;
  for (Numeric n : cfg.numerics) {
    if (!is_baked_only(n))
      for (uint32_t b : cfg.bands) jobs.push_back({{spectral::Mode::kSampled, b}, n});
    if (cfg.baked) jobs.push_back({{spectral::Mode::kBaked, 0}, n});
  }
  const size_t total = cfg.scenes.size() * (jobs.size() + 1);
  size_t done = 0;
  std::vector<ReportRow> rows;
  for (const std::string& path : cfg.scenes) {
    auto scene = scene::load_scene(path, lib);
    RenderOptions base;
    base.width = cfg.width;
    base.height = cfg.height;
    base.threads = cfg.threads;
    base.xyz = base.primid = true;
    RenderOptions ro = base;
    ro.mode = spectral::ModeSpec{spectral::Mode::kReference, 0};
    Renderer reference(*scene, ro);
    Frame truth;
    ReportRow ref_row{
        stem(path), "reference", Numeric::kFloat, 0, median_ms(reference, truth, cfg.repeats), {}};
    ref_row.error.pixels = truth.primid.size();
    rows.push_back(ref_row);
    if (progress) progress(++done, total);
    for (const Job& j : jobs) {
      RenderOptions o = base;
      o.mode = j.mode;
      o.numeric = j.numeric;
      Renderer r(*scene, o);
      Frame f;
      ReportRow row{stem(path),
                    j.mode.mode == spectral::Mode::kBaked ? "baked" : "sampled",
                    j.numeric,
                    j.mode.mode == spectral::Mode::kSampled ? j.mode.bands : 0,
                    median_ms(r, f, cfg.repeats),
                    {}};
      row.error = frame_error(*scene, f, truth);
      rows.push_back(row);
      if (progress) progress(++done, total);
    }
  }
  return rows;
}

std::vector<bool> pareto_front(const std::vector<ReportRow>& rows) {
  std::vector<bool> front(rows.size(), false);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].mode == "reference") continue;
    bool dominated = false;
    for (size_t k = 0; k < rows.size() && !dominated; ++k) {
      if (k == i || rows[k].scene != rows[i].scene || rows[k].mode == "reference") continue;
      const bool no_worse =
          rows[k].median_ms <= rows[i].median_ms && rows[k].error.mean_de <= rows[i].error.mean_de;
      const bool better =
          rows[k].median_ms < rows[i].median_ms || rows[k].error.mean_de < rows[i].error.mean_de;
      dominated = no_worse && better;
    }
    front[i] = !dominated;
  }
  return front;
}

std::string to_csv(const std::vector<ReportRow>& rows) {
  std::ostringstream out;
  out << "scene,mode,numeric,bands,median_ms,mean_de2000,p95_de2000,max_de2000,xyz_relative,pixels,"
         "pareto\n";
  const std::vector<bool> front = pareto_front(rows);
  char buf[256];
  for (size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& r = rows[i];
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%u,%.4f,%.6f,%.6f,%.6f,%.6e,%zu,%d\n", r.scene.c_str(),
                  r.mode.c_str(), to_string(r.numeric), r.bands, r.median_ms, r.error.mean_de,
                  r.error.p95_de, r.error.max_de, r.error.xyz_rel, r.error.pixels,
                  front[i] ? 1 : 0);
    out << buf;
  }
  return out.str();
}

std::string to_markdown(const std::vector<ReportRow>& rows, const ReportConfig& cfg) {
  std::ostringstream out;
  out << "# spectrast accuracy report\n\n"
      << cfg.width << "x" << cfg.height << " pixels, " << cfg.threads << " thread(s), median of "
      << cfg.repeats
      << " frames after a warm-up. Error against `reference` (double precision on the native 5 nm "
         "grid): "
         "CIEDE2000 per pixel over the pixels either frame covers, and the relative error of XYZ. "
         "**P** marks the Pareto front of time and mean error.\n\n";
  const std::vector<bool> front = pareto_front(rows);
  std::map<std::string, std::vector<size_t>> by_scene;
  std::vector<std::string> order;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!by_scene.count(rows[i].scene)) order.push_back(rows[i].scene);
    by_scene[rows[i].scene].push_back(i);
  }
  char buf[256];
  // What to pick: the fastest configuration under each target mean error, per scene; for any use,
  // for spectral outputs (sampled, float: per-band radiance) and without an FPU (fixed).
  const double targets[] = {2.0, 1.0, 0.5, 0.1};
  struct Use {
    const char* title;
    bool (*fits)(const ReportRow&);
  };
  const Use uses[] = {
      {"any configuration", [](const ReportRow& r) { return r.mode != "reference"; }},
      {"spectral outputs (`sampled:N`, float)",
       [](const ReportRow& r) { return r.mode == "sampled" && r.numeric == Numeric::kFloat; }},
      {"no FPU (fixed point)",
       [](const ReportRow& r) { return r.mode != "reference" && is_fixed(r.numeric); }},
  };
  out << "## What to pick\n\nThe fastest configuration whose mean CIEDE2000 is below the target.\n";
  for (const Use& use : uses) {
    out << "\n### For " << use.title
        << "\n\n| scene | < 2.0 | < 1.0 | < 0.5 | < 0.1 |\n|---|---|---|---|---|\n";
    for (const std::string& s : order) {
      out << "| " << s;
      for (double t : targets) {
        const ReportRow* best = nullptr;
        for (size_t i : by_scene[s]) {
          const ReportRow& r = rows[i];
          if (!use.fits(r) || r.error.mean_de >= t) continue;
          if (!best || r.median_ms < best->median_ms) best = &r;
        }
        if (best) {
          std::snprintf(buf, sizeof buf, " | %s (%.2f ms)", best->config().c_str(),
                        best->median_ms);
          out << buf;
        } else {
          out << " | reference";
        }
      }
      out << " |\n";
    }
  }
  for (const std::string& s : order) {
    out << "\n## " << s << "\n\n![error against time](" << s << ".png)\n\n"
        << "| configuration | median ms | mean dE00 | p95 dE00 | max dE00 | XYZ rel. | |\n"
        << "|---|---|---|---|---|---|---|\n";
    for (size_t i : by_scene[s]) {
      const ReportRow& r = rows[i];
      if (r.mode == "reference") {
        std::snprintf(buf, sizeof buf, "| reference | %.3f | 0 | 0 | 0 | 0 | |\n", r.median_ms);
      } else {
        std::snprintf(buf, sizeof buf, "| %s | %.3f | %.4f | %.4f | %.4f | %.2e | %s |\n",
                      r.config().c_str(), r.median_ms, r.error.mean_de, r.error.p95_de,
                      r.error.max_de, r.error.xyz_rel, front[i] ? "**P**" : "");
      }
      out << buf;
    }
  }
  return out.str();
}

}  // namespace spectrast::verify
