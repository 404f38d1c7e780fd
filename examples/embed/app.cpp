#include "app.h"

#include "runtime/asset_pack.h"
#include "runtime/frame_input.h"
#include "runtime/renderer.h"

namespace example {
namespace {

using namespace spectrast;

// The renderer's memory, sized for this product's configuration with room to spare; init()
// refuses a buffer smaller than Renderer::memory_bytes, so a larger scene fails loudly.
alignas(8) uint8_t g_memory[256 * 1024];

// A stand-in for an SPI panel driver with DMA: send() would start the transfer of a band and
// return at once; wait() would poll the DMA's done flag, giving up after a time limit. Here the
// "transfer" folds the band into a CRC-32 (what the panel received), so the frame can be checked.
struct Panel {
  uint32_t crc = 0xFFFFFFFFu;
  uint32_t bands = 0;
  bool busy[2] = {false, false};

  static void send(void* user, const runtime::Band& band) {
    auto* self = static_cast<Panel*>(user);
    const uint32_t row_bytes = uint32_t(band.width) * 2;  // RGB565
    for (int32_t y = 0; y < band.height; ++y) {
      const uint8_t* p = band.pixels + y * band.stride;
      for (uint32_t i = 0; i < row_bytes; ++i) {
        self->crc ^= p[i];
        for (int k = 0; k < 8; ++k)
          self->crc = (self->crc >> 1) ^ (0xEDB88320u & (0u - (self->crc & 1u)));
      }
    }
    self->busy[band.slot] = true;  // the DMA would clear this in its interrupt
    ++self->bands;
  }
  static bool wait(void* user, uint32_t slot) {
    auto* self = static_cast<Panel*>(user);
    for (uint32_t spins = 0; spins < 1000000; ++spins) {  // the time limit
      self->busy[slot] = false;                           // (the transfer above finished at once)
      if (!self->busy[slot]) return true;
    }
    return false;
  }
};

void append(char*& out, const char* s) {
  while (*s != '\0') *out++ = *s++;
}
void append_number(char*& out, uint32_t v, uint32_t base, int digits) {
  char tmp[12];
  int n = 0;
  do {
    tmp[n++] = "0123456789abcdef"[v % base];
    v /= base;
  } while (v != 0 || n < digits);
  while (n > 0) *out++ = tmp[--n];
}

}  // namespace

int run_app(const uint8_t* pack_bytes_ptr, uint32_t pack_bytes, uint32_t frames,
            void (*print)(const char*), runtime::VertexStage stage) {
  runtime::AssetPack pack;
  const runtime::PackError pe = pack.open(pack_bytes_ptr, pack_bytes);
  if (pe != runtime::PackError::kOk) {
    print("example: the asset pack: ");
    print(runtime::to_string(pe));
    print("\n");
    return 1;
  }
  runtime::RuntimeConfig config;  // 320x240 RGB565 in strips of 64 rows
  config.vertex_stage = stage;
  config.max_instances = pack.mesh_count();
  config.max_meshlets = 0;
  for (uint32_t m = 0; m < pack.mesh_count(); ++m)
    config.max_meshlets += pack.mesh(m).record->meshlet_count;
  {
    char line[96], *out = line;
    append(out, "example: renderer memory ");
    append_number(out, uint32_t(runtime::Renderer::memory_bytes(config, pack)), 10, 1);
    append(out, " of ");
    append_number(out, uint32_t(sizeof g_memory), 10, 1);
    append(out, " bytes\n");
    *out = '\0';
    print(line);
  }
  runtime::Renderer renderer;
  const runtime::InitError ie = renderer.init(config, pack, g_memory, sizeof g_memory);
  if (ie != runtime::InitError::kOk) {
    print("example: init: ");
    print(runtime::to_string(ie));
    print("\n");
    return 1;
  }

  // One instance a mesh, each with its packed material, unmoved; the pack's lights at full.
  runtime::Instance instances[8];
  const uint32_t count = pack.mesh_count() < 8 ? pack.mesh_count() : 8;
  for (uint32_t i = 0; i < count; ++i) {
    instances[i].mesh = i;
    instances[i].material = pack.mesh(i).record->material;
  }
  runtime::LightState lights[runtime::kMaxPackLights];
  for (uint32_t l = 0; l < pack.light_count(); ++l) {
    for (int k = 0; k < 3; ++k) lights[l].vector[k] = pack.light(l).vector[k];
  }
  runtime::FrameInput input;
  input.instances = instances;
  input.instance_count = count;
  input.lights = lights;
  input.light_count = pack.light_count();
  // tan(20 degrees): half the pack scene's 40-degree field of view, as a constant (no libm, so
  // every target computes the same frame).
  runtime::perspective(0.36397023f, 320.0f / 240.0f, pack.header().z_near, pack.header().z_far,
                       input.camera.projection);

  const runtime::PackHeader& h = pack.header();
  float offset[2] = {h.eye[0] - h.target[0], h.eye[2] - h.target[2]};
  const float c = 0.98078528f, s = 0.19509032f;  // cos and sin of a 32nd of a turn a frame
  Panel panel;
  const runtime::BandSink sink{&panel, Panel::send, Panel::wait};
  for (uint32_t f = 0; f < frames; ++f) {
    const float eye[3] = {h.target[0] + offset[0], h.eye[1], h.target[2] + offset[1]};
    runtime::look_at(eye, h.target, h.up, input.camera.view);
    panel.crc = 0xFFFFFFFFu;
    const runtime::FrameResult r = renderer.render(input, sink);
    char line[96], *out = line;
    append(out, "frame ");
    append_number(out, f, 10, 1);
    append(out, " crc32 ");
    append_number(out, ~panel.crc, 16, 8);
    append(out, " ");
    append(out, runtime::to_string(r.status));
    append(out, "\n");
    *out = '\0';
    print(line);
    if (r.status != runtime::FrameStatus::kOk) return 1;
    const float x = offset[0], z = offset[1];
    offset[0] = c * x + s * z;
    offset[1] = c * z - s * x;
  }
  return 0;
}

}  // namespace example
