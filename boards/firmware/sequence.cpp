#include "boards/firmware/sequence.h"

namespace spectrast::firmware {

runtime::BandSink HashingSink::sink() {
  runtime::BandSink s;
  s.user = this;
  s.send = [](void* user, const runtime::Band& b) {
    auto* self = static_cast<HashingSink*>(user);
    const uint32_t row = uint32_t(b.stride);  // a strip buffer holds rows of exactly its width
    for (int32_t y = 0; y < b.height; ++y)
      self->hash = fnv1a(self->hash, b.pixels + y * b.stride, row);
  };
  return s;
}

runtime::FrameResult render_sequence_frame(runtime::Renderer& r, const runtime::AssetPack& pack,
                                           uint32_t index, uint8_t* framebuffer, uint64_t* hash) {
  const runtime::RuntimeConfig& c = r.config();
  runtime::AnimationFrame f;
  runtime::animation_frame(pack, c.width, c.height, index, &f);
  const int32_t row = c.width * runtime::bytes_per_pixel(c.format);
  if (c.output == runtime::OutputMode::kFrame) {
    const runtime::FrameResult result = r.render(f.input, framebuffer, row);
    // Rows without padding: the frame's bytes in one run.
    if (hash != nullptr) *hash = fnv1a(kFnvOffset, framebuffer, uint32_t(row * c.height));
    return result;
  }
  if (hash == nullptr) return r.render(f.input, runtime::BandSink{});
  HashingSink sink;
  const runtime::FrameResult result = r.render(f.input, sink.sink());
  *hash = sink.hash;
  return result;
}

void rebake_spectrum(const runtime::AssetPack& pack, float* out) {
  const runtime::SpectralSampleRecord* s = pack.spectral_samples();
  for (uint32_t i = 0; i < pack.spectra().sample_count; ++i) {
    const float v = 0.25f + 0.75f * (s[i].nm - 380.0f) / 400.0f;
    out[i] = v < 0.05f ? 0.05f : v;
  }
}

uint64_t light_pairs_hash(const runtime::Renderer& r, const runtime::AssetPack& pack,
                          uint32_t light) {
  uint64_t h = kFnvOffset;
  for (uint32_t m = 0; m < pack.material_count(); ++m) {
    const runtime::BakedPairRecord& p = r.light_pair(m, light);
    h = fnv1a(h, reinterpret_cast<const uint8_t*>(&p), uint32_t(sizeof p));
  }
  return h;
}

}  // namespace spectrast::firmware
