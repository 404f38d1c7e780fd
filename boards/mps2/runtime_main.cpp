// The firmware component on the MPS2 board: the sequence (boards/firmware/sequence.h) from the
// pack linked into flash, rendered in strips (two strip buffers handed to a display stub, as a
// DMA-driven panel takes them) and then as whole frames, each frame's hash printed as the host's
// runtime_sequence prints it. Then what a frame cost in instructions (min, median, max; under
// QEMU's -icount shift=0), the RAM it used (data, bss, the renderer's memory and the stack's
// high-water mark, measured by painting the stack), and the flash the pack takes.
#include <cstdio>
#include <initializer_list>

#include "boards/firmware/sequence.h"
#include "boards/firmware/sequence_config.h"
#include "boards/mps2/cycle_timer.h"

extern const uint8_t kSequencePack[];
extern const uint32_t kSequencePack_bytes;
extern "C" uint32_t __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];

namespace {

using namespace spectrast;

// The stack's bound, stated (docs/firmware.md) and checked: the deepest frame measured plus room.
constexpr uint32_t kStackBound = 8 * 1024;
constexpr uint32_t kPaint = 0x5a5aa5a5u;
// Strip height in pixel rows (-DSPECTRAST_RUNTIME_STRIP_ROWS=N at configure time measures others;
// the frames are the same at every height).
#ifndef SPECTRAST_RUNTIME_STRIP_ROWS
#define SPECTRAST_RUNTIME_STRIP_ROWS firmware::kSequenceStripRows
#endif
constexpr int32_t kStripRows = SPECTRAST_RUNTIME_STRIP_ROWS;
// Carry slots (runtime/strip_carry.h; -DSPECTRAST_RUNTIME_CARRY_MESHLETS=N measures others: the
// frames are the same for any number).
#ifndef SPECTRAST_RUNTIME_CARRY_MESHLETS
#define SPECTRAST_RUNTIME_CARRY_MESHLETS runtime::RuntimeConfig{}.carry_meshlets
#endif
constexpr uint32_t kCarryMeshlets = SPECTRAST_RUNTIME_CARRY_MESHLETS;
// Meshlets without their lobe (runtime/lobe_bound.h; -DSPECTRAST_RUNTIME_LOBE_FREE=0 measures
// without them: the frames are the same).
#ifndef SPECTRAST_RUNTIME_LOBE_FREE
#define SPECTRAST_RUNTIME_LOBE_FREE 1
#endif
constexpr bool kLobeFree = SPECTRAST_RUNTIME_LOBE_FREE != 0;
// The vertex stage: the core's own (fixed point without an FPU) unless the build names one
// (-DSPECTRAST_RUNTIME_FIXED_VERTEX: the fixed-point stage on a core with an FPU too).
#ifdef SPECTRAST_RUNTIME_FIXED_VERTEX
constexpr runtime::VertexStage kVertexStage = runtime::VertexStage::kFixed;
#else
constexpr runtime::VertexStage kVertexStage = runtime::kNativeVertexStage;
#endif
constexpr uint32_t kStackBytes = 64 * 1024;  // mps2.ld STACK_BYTES

// The sequence's configuration as this image builds it (strip height, carry slots, stage).
runtime::RuntimeConfig image_config(const runtime::AssetPack& pack, runtime::OutputMode mode) {
  runtime::RuntimeConfig c = firmware::sequence_config(pack, mode, kStripRows);
  c.vertex_stage = kVertexStage;
  c.carry_meshlets = kCarryMeshlets;
  c.lobe_free_meshlets = kLobeFree;
  return c;
}
// Frames drawn: the whole sequence, or only its first N in strips for a profile
// (-DSPECTRAST_RUNTIME_PROFILE_FRAMES=N, for bench/mps2_profile.py: its log of every block
// executed is too large for all 72 frames).
#ifdef SPECTRAST_RUNTIME_PROFILE_FRAMES
constexpr uint32_t kFrames = SPECTRAST_RUNTIME_PROFILE_FRAMES;
constexpr bool kProfile = true;
#else
constexpr uint32_t kFrames = firmware::kSequenceFrames;
constexpr bool kProfile = false;
#endif

// The renderer's memory and, for whole frames, the framebuffer after it: the caller-owned buffer
// of renderer.h, larger than either configuration needs (the RAM figure counts what they use).
alignas(8) uint8_t g_memory[640 * 1024];

uint32_t* stack_limit() {
  return __stack_top - kStackBytes / 4;
}

// Every word of the stack below the current frame (less a margin for this call) gets the paint.
[[gnu::noinline]] void paint_stack() {
  // The stack pointer, less 256 bytes for this call's own frame.
  const auto sp = reinterpret_cast<uint32_t*>(uintptr_t(__builtin_frame_address(0)) - 256);
  for (uint32_t* p = stack_limit(); p < sp; ++p) *p = kPaint;
}
uint32_t stack_high_water() {
  uint32_t* p = stack_limit();
  while (p < __stack_top && *p == kPaint) ++p;
  return uint32_t(reinterpret_cast<uint8_t*>(__stack_top) - reinterpret_cast<uint8_t*>(p));
}

struct Counts {
  uint64_t v[kFrames];
  void report(const char* what) {
    for (uint32_t i = 1; i < kFrames; ++i)  // insertion sort: at most 36 values
      for (uint32_t j = i; j > 0 && v[j - 1] > v[j]; --j) {
        const uint64_t t = v[j];
        v[j] = v[j - 1], v[j - 1] = t;
      }
    std::printf("instructions per frame (%s): min %llu median %llu max %llu\n", what,
                (unsigned long long)v[0], (unsigned long long)v[kFrames / 2],
                (unsigned long long)v[kFrames - 1]);
  }
};

// What the panel's driver does with a strip here: note it (a DMA start would be a register write).
struct DisplayStub {
  const uint8_t* last = nullptr;
  runtime::BandSink sink() {
    runtime::BandSink s;
    s.user = this;
    s.send = [](void* user, const runtime::Band& b) {
      static_cast<DisplayStub*>(user)->last = b.pixels;
    };
    return s;
  }
};

}  // namespace

int main() {
  paint_stack();
  runtime::AssetPack pack;
  const runtime::PackError pe = pack.open(kSequencePack, kSequencePack_bytes);
  if (pe != runtime::PackError::kOk) {
    std::printf("runtime: the linked pack: %s\n", runtime::to_string(pe));
    return 1;
  }
  if (pack.header().animation_frames != firmware::kSequenceFrames) {
    std::printf("runtime: the linked pack's animation has %u frames, the sequence %u\n",
                unsigned(pack.header().animation_frames), unsigned(firmware::kSequenceFrames));
    return 1;
  }
  mps2::CycleTimer timer;
  timer.start();
  const uint32_t loop_ticks = timer.ticks_for_loop(1000000);  // 2,000,000 instructions
  const auto instructions = [&](uint32_t ticks) {
    return loop_ticks == 0 ? 0ull : (unsigned long long)ticks * 2000000ull / loop_ticks;
  };
  uint8_t* const ram = g_memory;
  const uint32_t data_bss =
      uint32_t((__data_end - __data_start) + (__bss_end - __bss_start)) * 4 - sizeof g_memory;
  int status = 0;
  size_t used[2] = {0, 0};
  uint64_t strip_hashes[firmware::kSequenceFrames];
  for (const runtime::OutputMode mode :
       {runtime::OutputMode::kStrips, runtime::OutputMode::kFrame}) {
    const bool strips = mode == runtime::OutputMode::kStrips;
    if (kProfile && !strips) break;
    const runtime::RuntimeConfig c = image_config(pack, mode);
    const size_t bytes = runtime::Renderer::memory_bytes(c, pack);
    uint8_t* framebuffer = ram + ((bytes + 7) & ~size_t{7});
    const size_t frame_bytes = strips ? 0 : size_t(c.width) * c.height * 2;
    if (((bytes + 7) & ~size_t{7}) + frame_bytes > sizeof g_memory) {
      std::printf("runtime: %zu bytes of memory needed, %zu here\n", bytes + frame_bytes,
                  sizeof g_memory);
      return 1;
    }
    used[strips ? 0 : 1] = bytes + frame_bytes;
    runtime::Renderer r;
    const runtime::InitError ie = r.init(c, pack, ram, bytes);
    if (ie != runtime::InitError::kOk) {
      std::printf("runtime: init: %s\n", runtime::to_string(ie));
      return 1;
    }
    Counts counts;
    DisplayStub display;
    for (uint32_t i = 0; i < kFrames; ++i) {
      runtime::AnimationFrame f;
      runtime::animation_frame(pack, c.width, c.height, i, &f);
      const uint32_t before = timer.ticks();
      const runtime::FrameResult m =
          strips ? r.render(f.input, display.sink()) : r.render(f.input, framebuffer, c.width * 2);
      counts.v[i] = instructions(timer.ticks() - before);
      uint64_t hash = 0;
      const runtime::FrameResult h =
          firmware::render_sequence_frame(r, pack, i, framebuffer, &hash);
      if (strips) {
        strip_hashes[i] = hash;
        std::printf("frame %u hash %016llx %s\n", unsigned(i), (unsigned long long)hash,
                    runtime::to_string(h.status));
        std::printf(
            "  %llu instructions, %u passes, %u meshlets drawn, %u culled, %u without "
            "their lobe\n",
            (unsigned long long)counts.v[i], unsigned(m.passes), unsigned(m.meshlets_drawn),
            unsigned(m.meshlets_culled), unsigned(m.meshlets_lobe_free));
      }
      if (!strips && hash != strip_hashes[i]) {
        std::printf("runtime: frame %u: whole frame %016llx, strips %016llx\n", unsigned(i),
                    (unsigned long long)hash, (unsigned long long)strip_hashes[i]);
        status = 1;
      }
      if (m.status != runtime::FrameStatus::kOk || h.status != runtime::FrameStatus::kOk)
        status = 1;
    }
    counts.report(strips ? "strips" : "whole frame");
  }
  // Light 0's spectrum replaced on the device (spectrum_bake.h): what the bake costs, and frame 0
  // drawn from it, as the host's runtime_sequence prints it.
  if (pack.has_spectra() && !kProfile) {
    runtime::RuntimeConfig c = image_config(pack, runtime::OutputMode::kStrips);
    c.light_spectra = true;
    const size_t bytes = runtime::Renderer::memory_bytes(c, pack);
    runtime::Renderer r;
    if (bytes > sizeof g_memory || r.init(c, pack, ram, bytes) != runtime::InitError::kOk) {
      std::printf("runtime: init with light spectra failed\n");
      return 1;
    }
    float spectrum[spectral::kMaxSamples];
    firmware::rebake_spectrum(pack, spectrum);
    const uint32_t before = timer.ticks();
    const runtime::BakeError be = r.set_light_spectrum(0, spectrum, pack.spectra().sample_count);
    const unsigned long long bake = instructions(timer.ticks() - before);
    uint64_t hash = 0;
    const runtime::FrameResult f = firmware::render_sequence_frame(r, pack, 0, nullptr, &hash);
    std::printf("frame 0 rebaked: pairs %016llx, %s; pixels %016llx %s\n",
                (unsigned long long)firmware::light_pairs_hash(r, pack, 0), runtime::to_string(be),
                (unsigned long long)hash, runtime::to_string(f.status));
    std::printf(
        "re-bake of light 0 (%u materials, %u samples): %llu instructions; renderer %u bytes with "
        "light spectra\n",
        unsigned(pack.material_count()), unsigned(pack.spectra().sample_count), bake,
        unsigned(bytes));
    if (be != runtime::BakeError::kOk || f.status != runtime::FrameStatus::kOk) status = 1;
  }
  const uint32_t stack = stack_high_water();
  std::printf(
      "RAM: data+bss %u (without the memory buffer), renderer strips %u (whole frame %u with its "
      "framebuffer), stack "
      "high water %u (bound %u): strips %u bytes, whole frame %u bytes\n",
      unsigned(data_bss), unsigned(used[0]), unsigned(used[1]), unsigned(stack),
      unsigned(kStackBound), unsigned(data_bss + used[0] + stack),
      unsigned(data_bss + used[1] + stack));
  std::printf(
      "pack in flash: %u bytes; strips of %d rows, %u carry slots, lobe-free meshlets %s; %s "
      "vertex stage\n",
      unsigned(kSequencePack_bytes), int(kStripRows), unsigned(kCarryMeshlets),
      kLobeFree ? "on" : "off",
      kVertexStage == runtime::VertexStage::kFixed ? "fixed-point" : "float");
  if (stack > kStackBound) {
    std::printf("runtime: the stack reached %u bytes, past its bound of %u\n", unsigned(stack),
                unsigned(kStackBound));
    status = 1;
  }
  return status;
}
