// libFuzzer target: the scene parser on arbitrary bytes. Every failure must be a SceneError with
// a message; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/cli_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto lib = spectrast::apps::load_library();
  try {
    const auto scene = spectrast::scene::parse_scene(
        std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/fuzz.json", *lib);
    (void)scene->triangle_count();
  } catch (const spectrast::scene::SceneError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
