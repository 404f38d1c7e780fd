// The firmware component (runtime/) driving a board's display: the one frame loop of the
// simulator, the Linux boards and the MPS2 images. Each strip the runtime finishes goes into the
// display's memory as a panel's DMA would take it: byte for byte when the display's layout is one
// the runtime writes (RGB565, RGB888, XRGB8888), else each pixel's 8-bit channels moved into the
// display's bit fields (no dither for fields narrower than 8 bits).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "boards/firmware/sequence_config.h"
#include "platform/display.h"
#include "runtime/animation.h"
#include "runtime/renderer.h"

namespace spectrast::boards {

class RuntimeDisplay {
 public:
  // "" or why the pack cannot be drawn on this display (its size, its layout, the runtime's
  // configuration). The pack must outlive this object.
  std::string init(const runtime::AssetPack& pack, const platform::DisplayGeometry& display,
                   int32_t strip_rows = firmware::kSequenceStripRows);

  // `input`'s frame into `pixels` (the display's buffer, its geometry's stride). `hash`, when not
  // null, gets the FNV-1a of the runtime's rows as it wrote them (boards/firmware/frame_hash.h),
  // the figure the MPS2 images and runtime_sequence print.
  runtime::FrameResult render(const runtime::FrameInput& input, uint8_t* pixels, uint64_t* hash);
  // Frame `frame` of the pack's animation (runtime/animation.h), as render() draws it.
  runtime::FrameResult render_animation(uint32_t frame, uint8_t* pixels, uint64_t* hash);

  // Light `light`'s spectrum re-baked by the component (a pack with spectra: init reserves room).
  runtime::BakeError set_light_spectrum(uint32_t light, const float* values, uint32_t count) {
    return renderer_.set_light_spectrum(light, values, count);
  }

  const runtime::RuntimeConfig& config() const { return renderer_.config(); }
  bool repacks() const { return repack_; }  // the layout is not one the runtime writes

 private:
  const runtime::AssetPack* pack_ = nullptr;
  runtime::AnimationFrame frame_;
  std::vector<uint64_t> memory_;
  runtime::Renderer renderer_;
  platform::DisplayGeometry display_;
  bool repack_ = false;
};

// `bytes` opened as a pack into `storage` (8-byte aligned, as AssetPack::open wants); "" or the
// error, naming `name`.
std::string open_pack(const std::string& name, const std::vector<uint8_t>& bytes,
                      std::vector<uint64_t>* storage, runtime::AssetPack* pack);
// The same for a pack file.
std::string open_pack_file(const std::string& path, std::vector<uint64_t>* storage,
                           runtime::AssetPack* pack);

// The runtime's format for a display layout, or false when it writes none of that layout.
bool runtime_format_for(const platform::PixelLayout& layout, runtime::PixelFormat* format);

}  // namespace spectrast::boards
