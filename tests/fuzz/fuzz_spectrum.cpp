// libFuzzer target: spectrum files (two-column CSV and CGATS through lcms2) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/cli_common.h"
#include "scene/spectrum_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto lib = spectrast::apps::load_library();
  spectrast::scene::Scene scene;
  const spectrast::scene::JsonReader reader("fuzz.json");
  const spectrast::scene::SpectrumParser parser(reader, *lib, scene, "");
  try {
    const auto s = parser.from_text(std::string(reinterpret_cast<const char*>(data), size),
                                    "fuzz.csv", "/lights/0/spectrum");
    // A spectrum that passed validation integrates to a finite, non-negative number.
    const double v = s.integral(300, 900);
    if (!(v >= 0) || v - v != 0) __builtin_trap();
  } catch (const spectrast::scene::SceneError&) {
  }
  return 0;
}
