// A reduced accuracy report (three scenes, five band counts, float, fixed and
// fixed-mcu), asserting what must hold: baked within 0.05 CIEDE2000 (max) of reference in every
// number format, error falling with N for smooth spectra, laser lines never lost at any N.
#include <gtest/gtest.h>

#include "apps/cli_common.h"
#include "verify/accuracy_report.h"

namespace spectrast::test {
namespace {

const std::vector<verify::ReportRow>& rows() {
  static const std::vector<verify::ReportRow> r = [] {
    const auto lib = apps::load_library();
    verify::ReportConfig cfg;
    const std::string dir = std::string(SPECTRAST_SOURCE) + "/scenes/accuracy/";
    cfg.scenes = {dir + "tcs-d65.json", dir + "lasers.json", dir + "metals.json"};
    cfg.bands = {2, 4, 8, 16, 32};
    cfg.repeats = 1;
    cfg.width = 96;
    cfg.height = 72;
    return verify::run_report(cfg, *lib);
  }();
  return r;
}

TEST(Accuracy, BakedIsWithinFiveHundredthsOfReferenceEverywhere) {
  int checked = 0;
  for (const auto& r : rows()) {
    if (r.mode != "baked") continue;
    EXPECT_LT(r.error.max_de, 0.05) << r.scene << " " << r.config();
    EXPECT_GT(r.error.pixels, 1000u) << r.scene;
    ++checked;
  }
  EXPECT_EQ(checked, 9);  // three scenes, float, fixed and fixed-mcu
}

TEST(Accuracy, SampledErrorFallsWithBandsForSmoothSpectra) {
  for (const scene::Numeric n : {scene::Numeric::kFloat, scene::Numeric::kFixed}) {
    double previous = 1e9;
    int steps = 0;
    for (const auto& r : rows()) {
      if (r.scene != "tcs-d65" || r.mode != "sampled" || r.numeric != n) continue;
      EXPECT_LT(r.error.mean_de, previous) << r.config();
      previous = r.error.mean_de;
      ++steps;
    }
    EXPECT_EQ(steps, 5);
    EXPECT_LT(previous, 0.5);  // 32 bands
  }
}

TEST(Accuracy, LaserLinesAreNeverLost) {
  int checked = 0;
  for (const auto& r : rows()) {
    if (r.scene != "lasers" || r.mode == "reference") continue;
    EXPECT_LT(r.error.max_de, 0.01) << r.config();
    EXPECT_LT(r.error.xyz_rel, 1e-5) << r.config();
    ++checked;
  }
  EXPECT_EQ(checked, 13);  // sampled at five band counts, float and fixed; baked in three formats
}

TEST(Accuracy, ParetoFrontIsNonEmptyPerScene) {
  const std::vector<bool> front = verify::pareto_front(rows());
  for (const char* s : {"tcs-d65", "lasers", "metals"}) {
    bool any = false;
    for (size_t i = 0; i < rows().size(); ++i) any = any || (front[i] && rows()[i].scene == s);
    EXPECT_TRUE(any) << s;
  }
}

}  // namespace
}  // namespace spectrast::test
