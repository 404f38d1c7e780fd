// The example on a desktop: the pack from its C++ source linked in, lines to stdout.
//   example-host [fixed]   fixed: the vertex stage of a core without an FPU (the Cortex-M3's)
#include <cstdio>
#include <cstring>

#include "app.h"

extern const uint8_t kExamplePack[];
extern const uint32_t kExamplePack_bytes;

int main(int argc, char** argv) {
  using spectrast::runtime::VertexStage;
  const bool fixed = argc > 1 && std::strcmp(argv[1], "fixed") == 0;
  if (argc > 1 && !fixed) {
    std::fprintf(stderr, "usage: %s [fixed]\n", argv[0]);
    return 2;
  }
  return example::run_app(
      kExamplePack, kExamplePack_bytes, 8, [](const char* s) { std::fputs(s, stdout); },
      fixed ? VertexStage::kFixed : VertexStage::kFloat);
}
