// Prepares what the firmware component draws: a scene file to an asset pack
// (runtime/asset_format.h), as a binary file to load at run time and optionally as C++ to link
// into flash.
//   pack_assets SCENE.json OUT.spak [--cpp OUT.cpp NAME]
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "apps/cli_common.h"
#include "platform/atomic_file.h"
#include "spectrast_version.h"
#include "tools/asset_packer.h"

int main(int argc, char** argv) {
  using namespace spectrast;
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("pack_assets %s (%s), pack layout version %u\n", SPECTRAST_VERSION,
                SPECTRAST_REVISION, unsigned(runtime::kPackVersion));
    return 0;
  }
  if (argc != 3 && !(argc == 6 && std::strcmp(argv[3], "--cpp") == 0)) {
    std::fprintf(stderr, "usage: %s SCENE.json OUT.spak [--cpp OUT.cpp NAME]\n", argv[0]);
    return 2;
  }
  try {
    const auto lib = apps::load_library();
    const auto scene = scene::load_scene(argv[1], *lib);
    const std::vector<uint8_t> pack = tools::build_pack(*scene);
    const auto write = [](const char* path, const void* data, size_t n) {
      const std::string error =
          platform::write_atomically(path, [&](const std::string& temp) -> std::string {
            std::ofstream f(temp, std::ios::binary);
            f.write(static_cast<const char*>(data), std::streamsize(n));
            f.close();
            return f ? "" : "cannot write";
          });
      if (!error.empty()) throw scene::SceneError(std::string(path) + ": " + error);
    };
    write(argv[2], pack.data(), pack.size());
    if (argc == 6) {
      const std::string cpp = tools::pack_as_cpp(pack, argv[5], argv[1]);
      write(argv[4], cpp.data(), cpp.size());
    }
    std::printf("%s: %zu bytes\n", argv[2], pack.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pack_assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
