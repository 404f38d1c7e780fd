// Error against run time: each accuracy scene rendered once in `reference`, then in every fast
// configuration (sampled:N and baked, float and fixed), each timed (median over repeats) and
// compared with the reference (verify/frame_error.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "verify/frame_error.h"

namespace spectrast::verify {

using scene::Numeric;

struct ReportConfig {
  std::vector<std::string> scenes;
  std::vector<uint32_t> bands{1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 95};
  bool baked = true;
  std::vector<Numeric> numerics{Numeric::kFloat, Numeric::kFixed, Numeric::kFixedMcu};
  int repeats = 5;  // timed frames per configuration, after one warm-up
  int32_t width = 160, height = 120;
  unsigned threads = 1;
};

struct ReportRow {
  std::string scene;  // file stem
  std::string mode;   // "reference", "sampled", "baked"
  Numeric numeric = Numeric::kFloat;
  uint32_t bands = 0;  // sampled only
  double median_ms = 0;
  FrameError error;
  std::string config() const;  // "sampled:16 fixed"
};

// Calls progress(done, total) after every configuration.
std::vector<ReportRow> run_report(const ReportConfig& config, const platform::SpectralLibrary& lib,
                                  const std::function<void(size_t, size_t)>& progress = {});

// Rows on the Pareto front of (time, mean CIEDE2000) within one scene: none faster and better.
std::vector<bool> pareto_front(const std::vector<ReportRow>& rows);

std::string to_csv(const std::vector<ReportRow>& rows);
std::string to_markdown(const std::vector<ReportRow>& rows, const ReportConfig& config);

}  // namespace spectrast::verify
