// Prepares what the firmware component draws: a scene file to an asset pack
// (runtime/asset_format.h), as a binary file to load at run time and optionally as C++ to link
// into flash.
//   pack_assets SCENE.json OUT.spak [--spectra] [--cpp OUT.cpp NAME]
//     --spectra: also what the device needs to re-bake a light's spectrum (spectrum_bake.h)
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
  // SCENE OUT, then the options in any order.
  tools::PackOptions options;
  const char* cpp_path = nullptr;
  const char* cpp_name = nullptr;
  bool usage = argc < 3;
  for (int i = 3; i < argc && !usage; ++i) {
    if (std::strcmp(argv[i], "--spectra") == 0) {
      options.spectra = true;
    } else if (std::strcmp(argv[i], "--cpp") == 0 && i + 2 < argc) {
      cpp_path = argv[++i];
      cpp_name = argv[++i];
    } else {
      usage = true;
    }
  }
  if (usage) {
    std::fprintf(stderr, "usage: %s SCENE.json OUT.spak [--spectra] [--cpp OUT.cpp NAME]\n",
                 argv[0]);
    return 2;
  }
  try {
    const auto lib = apps::load_library();
    const auto scene = apps::load_scene(argv[1], *lib);
    const std::vector<uint8_t> pack = tools::build_pack(*scene, options);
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
    if (cpp_path != nullptr) {
      const std::string cpp = tools::pack_as_cpp(pack, cpp_name, argv[1]);
      write(cpp_path, cpp.data(), cpp.size());
    }
    std::printf("%s: %zu bytes\n", argv[2], pack.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pack_assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
