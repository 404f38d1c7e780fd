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

}  // namespace spectrast::firmware
