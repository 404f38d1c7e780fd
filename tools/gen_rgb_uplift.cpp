// The RGB-to-spectrum tables (spectral/rgb_uplift.h), computed at build time: for sRGB, Rec.2020
// and Display P3 in turn, the sigmoid-polynomial coefficients of every node of the table, found
// by Gauss-Newton in CIELAB (Jakob and Hanika 2019, section 4: the residual is the Lab difference
// between the node's colour and the colour of its spectrum lit by the space's white and seen by
// the CIE 1931 observer). Each node starts from its neighbour's solution, outwards from a fifth
// of the brightness scale, as the paper's optimiser does, so the coefficients vary smoothly and
// interpolate well.
//   gen_rgb_uplift COLORD_DIR OUT.bin    (three UpliftTables, in that order, raw floats)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "platform/atomic_file.h"
#include "platform/spectral_data.h"
#include "scene/rgb_uplift_fit.h"
#include "spectral/color_space.h"
#include "spectral/rgb_uplift.h"

namespace {

using namespace spectrast;
void build(const scene::UpliftFit& fit, spectral::UpliftTable* t) {
  const int n = spectral::kUpliftResolution;
  for (int k = 0; k < n; ++k) t->scale[k] = float(spectral::uplift_scale(k));
  const int start = n / 5;
  for (int l = 0; l < 3; ++l) {
    for (int j = 0; j < n; ++j) {
      const double y = double(j) / (n - 1);
      for (int i = 0; i < n; ++i) {
        const double x = double(i) / (n - 1);
        const auto node = [&](int k, spectral::SigmoidPolynomial* c) {
          const double z = spectral::uplift_scale(k);
          double rgb[3];
          rgb[l] = z, rgb[(l + 1) % 3] = x * z, rgb[(l + 2) % 3] = y * z;
          fit.fit(rgb, c);
          float* out = t->coeff[l][k][j][i];
          out[0] = float(c->c0), out[1] = float(c->c1), out[2] = float(c->c2);
        };
        spectral::SigmoidPolynomial c;
        for (int k = start; k < n; ++k) node(k, &c);
        const float* mid = t->coeff[l][start][j][i];
        c = {mid[0], mid[1], mid[2]};
        for (int k = start - 1; k >= 0; --k) node(k, &c);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s COLORD_DIR OUT.bin\n", argv[0]);
    return 2;
  }
  std::string error;
  const auto lib = platform::SpectralLibrary::load(argv[1], platform::default_metals_dir(), &error);
  if (!lib) {
    std::fprintf(stderr, "gen_rgb_uplift: %s\n", error.c_str());
    return 1;
  }
  const platform::TabulatedSpectrum* d65 = lib->find("CIE-D65");
  if (d65 == nullptr) {
    std::fprintf(stderr, "gen_rgb_uplift: no CIE-D65 in %s\n", argv[1]);
    return 1;
  }
  const spectral::Spectrum white = spectral::Spectrum::table(d65->view());
  const spectral::RgbColorSpace* spaces[] = {&spectral::kSrgb, &spectral::kRec2020,
                                             &spectral::kDisplayP3};
  auto tables = std::make_unique<spectral::UpliftTable[]>(3);
  for (int s = 0; s < 3; ++s)
    build(scene::UpliftFit(lib->observer(), white, *spaces[s]), &tables[s]);
  const std::string e = platform::write_atomically(argv[2], [&](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary);
    f.write(reinterpret_cast<const char*>(tables.get()), 3 * sizeof(spectral::UpliftTable));
    f.close();
    return f ? std::string() : std::string("cannot write");
  });
  if (!e.empty()) {
    std::fprintf(stderr, "gen_rgb_uplift: %s: %s\n", argv[2], e.c_str());
    return 1;
  }
  return 0;
}
