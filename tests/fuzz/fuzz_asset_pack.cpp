// libFuzzer target: AssetPack::open on arbitrary bytes, its checksum made to match so the
// structure checks behind it are reached; a pack it accepts is then drawn (with light 0's
// spectrum re-baked from its spectra, when it holds them), which must not crash or read outside
// the buffer (AddressSanitizer).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "boards/firmware/sequence.h"
#include "runtime/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace spectrast::runtime;
  std::vector<uint32_t> words((size + 3) / 4 + 1);
  std::memcpy(words.data(), data, size);
  if (size >= sizeof(PackHeader)) {
    auto* h = reinterpret_cast<PackHeader*>(words.data());
    if (h->total_bytes >= sizeof(PackHeader) && h->total_bytes <= size) {
      h->checksum =
          fnv1a32(kFnv32Offset, reinterpret_cast<const uint8_t*>(words.data()) + sizeof(PackHeader),
                  h->total_bytes - uint32_t(sizeof(PackHeader)));
    }
  }
  AssetPack pack;
  if (pack.open(words.data(), size) != PackError::kOk) return 0;
  RuntimeConfig c;
  c.width = 64, c.height = 48;
  c.max_instances = pack.mesh_count() < 8 ? pack.mesh_count() : 8;
  c.max_meshlets = 1u << 16;
  c.light_spectra = pack.has_spectra();
  std::vector<uint64_t> memory((Renderer::memory_bytes(c, pack) + 7) / 8);
  Renderer r;
  if (r.init(c, pack, memory.data(), memory.size() * 8) != InitError::kOk) return 0;
  if (pack.has_spectra()) {
    std::vector<float> spectrum(pack.spectra().sample_count);
    spectrast::firmware::rebake_spectrum(pack, spectrum.data());
    (void)r.set_light_spectrum(0, spectrum.data(), uint32_t(spectrum.size()));
  }
  spectrast::runtime::AnimationFrame f;
  spectrast::runtime::animation_frame(pack, c.width, c.height, 1, &f);
  (void)r.render(f.input, BandSink{});
  return 0;
}
