// The example on a desktop: the pack from its C++ source linked in, lines to stdout.
#include <cstdio>

#include "app.h"

extern const uint8_t kExamplePack[];
extern const uint32_t kExamplePack_bytes;

int main() {
  return example::run_app(kExamplePack, kExamplePack_bytes, 8,
                          [](const char* s) { std::fputs(s, stdout); });
}
