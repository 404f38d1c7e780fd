// The sequence (sequence.h) rendered by the firmware component on this machine from a pack
// file, one line per frame: what the MPS2 images print, for run_mps2.sh to compare.
//   runtime_sequence PACK.spak [frame | strips [ROWS [float | fixed]]]  (ROWS: strip height in
//   pixels)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "boards/firmware/sequence.h"
#include "boards/firmware/sequence_config.h"

int main(int argc, char** argv) {
  using namespace spectrast;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PACK.spak [frame | strips [ROWS [float | fixed]]]\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<char> file((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  std::vector<uint32_t> words((file.size() + 3) / 4);  // 4-byte aligned, as open() wants
  std::memcpy(words.data(), file.data(), file.size());
  runtime::AssetPack pack;
  const runtime::PackError e = pack.open(words.data(), file.size());
  if (!in || e != runtime::PackError::kOk) {
    std::fprintf(stderr, "%s: %s\n", argv[1], in ? runtime::to_string(e) : "cannot read");
    return 1;
  }
  const bool frame = argc > 2 && std::strcmp(argv[2], "frame") == 0;
  const int32_t rows = argc > 3 ? std::atoi(argv[3]) : firmware::kSequenceStripRows;
  runtime::RuntimeConfig c = firmware::sequence_config(
      pack, frame ? runtime::OutputMode::kFrame : runtime::OutputMode::kStrips, rows);
  if (argc > 4) {
    if (std::strcmp(argv[4], "fixed") != 0 && std::strcmp(argv[4], "float") != 0) {
      std::fprintf(stderr, "runtime_sequence: the vertex stage is float or fixed, not %s\n",
                   argv[4]);
      return 2;
    }
    c.vertex_stage = std::strcmp(argv[4], "fixed") == 0 ? runtime::VertexStage::kFixed
                                                        : runtime::VertexStage::kFloat;
  }
  std::vector<uint64_t> memory((runtime::Renderer::memory_bytes(c, pack) + 7) / 8);
  runtime::Renderer r;
  const runtime::InitError ie = r.init(c, pack, memory.data(), memory.size() * 8);
  if (ie != runtime::InitError::kOk) {
    std::fprintf(stderr, "runtime_sequence: %s\n", runtime::to_string(ie));
    return 1;
  }
  std::vector<uint8_t> framebuffer(size_t(c.width) * c.height * 4);
  int status = 0;
  for (uint32_t i = 0; i < firmware::kSequenceFrames; ++i) {
    uint64_t hash = 0;
    const runtime::FrameResult f =
        firmware::render_sequence_frame(r, pack, i, framebuffer.data(), &hash);
    std::printf("frame %u hash %016llx %s\n", unsigned(i), (unsigned long long)hash,
                runtime::to_string(f.status));
    std::fprintf(stderr,
                 "frame %u: %u passes, %u meshlets drawn, %u culled, %u without their lobe; "
                 "triangles %u submitted, %u drawn, %u culled, %u degenerate, %u outside the "
                 "strip\n",
                 unsigned(i), unsigned(f.passes), unsigned(f.meshlets_drawn),
                 unsigned(f.meshlets_culled), unsigned(f.meshlets_lobe_free),
                 unsigned(f.stats.submitted), unsigned(f.stats.drawn), unsigned(f.stats.culled),
                 unsigned(f.stats.degenerate), unsigned(f.stats.outside));
    if (f.status != runtime::FrameStatus::kOk) status = 1;
  }
  // Light 0 re-baked with the check's spectrum (sequence.h), then frame 0 again: as the MPS2
  // images print it.
  if (pack.has_spectra()) {
    c.light_spectra = true;
    std::vector<uint64_t> rebake_memory((runtime::Renderer::memory_bytes(c, pack) + 7) / 8);
    runtime::Renderer rb;
    if (rb.init(c, pack, rebake_memory.data(), rebake_memory.size() * 8) !=
        runtime::InitError::kOk) {
      std::fprintf(stderr, "runtime_sequence: init with light spectra failed\n");
      return 1;
    }
    std::vector<float> spectrum(pack.spectra().sample_count);
    firmware::rebake_spectrum(pack, spectrum.data());
    const runtime::BakeError be =
        rb.set_light_spectrum(0, spectrum.data(), uint32_t(spectrum.size()));
    uint64_t hash = 0;
    const runtime::FrameResult f =
        firmware::render_sequence_frame(rb, pack, 0, framebuffer.data(), &hash);
    std::printf("frame 0 rebaked: pairs %016llx, %s; pixels %016llx %s\n",
                (unsigned long long)firmware::light_pairs_hash(rb, pack, 0), runtime::to_string(be),
                (unsigned long long)hash, runtime::to_string(f.status));
    if (be != runtime::BakeError::kOk || f.status != runtime::FrameStatus::kOk) status = 1;
  }
  return status;
}
