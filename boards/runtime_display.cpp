#include "boards/runtime_display.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include "boards/firmware/frame_hash.h"
#include "boards/firmware/sequence_config.h"
#include "platform/pixel_layout.h"

namespace spectrast::boards {

bool runtime_format_for(const platform::PixelLayout& layout, runtime::PixelFormat* format) {
  if (layout == platform::kLayoutRgb565) {
    *format = runtime::PixelFormat::kRgb565;
  } else if (layout == platform::kLayoutRgb888) {
    *format = runtime::PixelFormat::kRgb888;
  } else if (layout == platform::kLayoutXrgb8888) {
    *format = runtime::PixelFormat::kXrgb8888;
  } else {
    return false;
  }
  return true;
}

std::string open_pack(const std::string& name, const std::vector<uint8_t>& bytes,
                      std::vector<uint64_t>* storage, runtime::AssetPack* pack) {
  storage->assign((bytes.size() + 7) / 8, 0);
  if (!bytes.empty()) std::memcpy(storage->data(), bytes.data(), bytes.size());
  const runtime::PackError e = pack->open(storage->data(), bytes.size());
  if (e != runtime::PackError::kOk) return name + ": not a usable asset pack: " + to_string(e);
  return "";
}

std::string open_pack_file(const std::string& path, std::vector<uint64_t>* storage,
                           runtime::AssetPack* pack) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open the asset pack";
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) return path + ": cannot read the asset pack";
  return open_pack(path, bytes, storage, pack);
}

namespace {

// An 8-bit channel as a `length`-bit field value, rounded to nearest.
uint32_t field_value(uint8_t v, uint32_t length) {
  const uint32_t max = (1u << length) - 1;
  return (uint32_t(v) * max + 127) / 255;
}

struct CopySink {
  const platform::DisplayGeometry* display;
  uint8_t* pixels;
  bool repack;
  uint64_t hash;

  void take(const runtime::Band& b) {
    const uint32_t row_bytes = uint32_t(b.width) * uint32_t(b.stride / b.width);
    const platform::PixelLayout& l = display->layout;
    for (int32_t y = 0; y < b.height; ++y) {
      const uint8_t* in = b.pixels + size_t(y) * b.stride;
      hash = firmware::fnv1a(hash, in, row_bytes);
      uint8_t* out = pixels + size_t(b.y + y) * display->stride + size_t(b.x) * l.bytes_per_pixel();
      if (!repack) {
        std::memcpy(out, in, row_bytes);
        continue;
      }
      for (int32_t x = 0; x < b.width; ++x, in += 3, out += l.bytes_per_pixel()) {
        const uint32_t word = field_value(in[0], l.red.length) << l.red.offset |
                              field_value(in[1], l.green.length) << l.green.offset |
                              field_value(in[2], l.blue.length) << l.blue.offset;
        platform::store_pixel(l, word, out);
      }
    }
  }
};

}  // namespace

std::string RuntimeDisplay::init(const runtime::AssetPack& pack,
                                 const platform::DisplayGeometry& display, int32_t strip_rows) {
  if (const char* why = platform::layout_problem(display.layout))
    return std::string("the display's pixel layout: ") + why;
  display_ = display;
  pack_ = &pack;
  runtime::RuntimeConfig c =
      firmware::sequence_config(pack, runtime::OutputMode::kStrips, strip_rows);
  c.width = display.width;
  c.height = display.height;
  repack_ = !runtime_format_for(display.layout, &c.format);
  c.light_spectra = pack.has_spectra();
  if (repack_) c.format = runtime::PixelFormat::kRgb888;
  const size_t bytes = runtime::Renderer::memory_bytes(c, pack);
  if (bytes == 0) {
    return "the firmware component cannot draw " + std::to_string(display.width) + "x" +
           std::to_string(display.height) + " (at most " + std::to_string(raster::kMaxViewportPx) +
           " pixels a side)";
  }
  memory_.assign((bytes + 7) / 8, 0);
  const runtime::InitError e = renderer_.init(c, pack, memory_.data(), memory_.size() * 8);
  if (e != runtime::InitError::kOk)
    return std::string("the firmware component: ") + runtime::to_string(e);
  return "";
}

runtime::FrameResult RuntimeDisplay::render(const runtime::FrameInput& input, uint8_t* pixels,
                                            uint64_t* hash) {
  CopySink copy{&display_, pixels, repack_, firmware::kFnvOffset};
  runtime::BandSink sink;
  sink.user = &copy;
  sink.send = [](void* user, const runtime::Band& b) { static_cast<CopySink*>(user)->take(b); };
  const runtime::FrameResult r = renderer_.render(input, sink);
  if (hash != nullptr) *hash = copy.hash;
  return r;
}

runtime::FrameResult RuntimeDisplay::render_animation(uint32_t frame, uint8_t* pixels,
                                                      uint64_t* hash) {
  const runtime::RuntimeConfig& c = renderer_.config();
  runtime::animation_frame(*pack_, c.width, c.height, frame, &frame_);
  return render(frame_.input, pixels, hash);
}

}  // namespace spectrast::boards
