// A program of someone else's that uses spectrast's firmware component: opens an asset pack,
// renders the pack's first animation frame into a whole RGB565 framebuffer and prints the
// frame's FNV-1a hash and its count of lit pixels. Built against the installed package (CMake
// and pkg-config) and as a subproject, it must print the same line every way.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "runtime/animation.h"
#include "runtime/asset_pack.h"
#include "runtime/renderer.h"

int main(int argc, char** argv) {
  using namespace spectrast::runtime;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PACK.spak\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<char> file((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  std::vector<uint32_t> words((file.size() + 3) / 4);
  for (size_t i = 0; i < file.size(); ++i) reinterpret_cast<char*>(words.data())[i] = file[i];
  AssetPack pack;
  if (const PackError e = pack.open(words.data(), file.size()); e != PackError::kOk) {
    std::fprintf(stderr, "%s: %s\n", argv[1], to_string(e));
    return 1;
  }
  RuntimeConfig c;
  c.width = int32_t(pack.header().width);
  c.height = int32_t(pack.header().height);
  c.output = OutputMode::kFrame;
  c.max_instances = pack.mesh_count();
  std::vector<uint64_t> memory((Renderer::memory_bytes(c, pack) + 7) / 8);
  Renderer r;
  if (const InitError e = r.init(c, pack, memory.data(), memory.size() * 8); e != InitError::kOk) {
    std::fprintf(stderr, "init: %s\n", to_string(e));
    return 1;
  }
  AnimationFrame f;
  animation_frame(pack, c.width, c.height, 0, &f);
  std::vector<uint16_t> frame(size_t(c.width) * c.height);
  const FrameResult result =
      r.render(f.input, reinterpret_cast<uint8_t*>(frame.data()), c.width * 2);
  if (result.status != FrameStatus::kOk) {
    std::fprintf(stderr, "render: %s\n", to_string(result.status));
    return 1;
  }
  uint32_t hash = 2166136261u, lit = 0;
  for (uint16_t p : frame) {
    hash = (hash ^ (p & 0xff)) * 16777619u;
    hash = (hash ^ (p >> 8)) * 16777619u;
    lit += p != 0 ? 1 : 0;
  }
  std::printf("frame 0: hash %08x, %u lit pixels\n", hash, lit);
  return 0;
}
