#include "platform/exr_file.h"

#include <cstdio>
#include <exception>

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

#include "platform/atomic_file.h"

namespace spectrast::platform {
namespace {

Imf::PixelType pixel_type(ExrType t) {
  switch (t) {
    case ExrType::kHalf:
      return Imf::HALF;
    case ExrType::kFloat:
      return Imf::FLOAT;
    case ExrType::kUint:
      return Imf::UINT;
  }
  return Imf::FLOAT;
}

}  // namespace

std::string spectral_channel_name(double nm) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "S0.%.6fnm", nm);
  std::string s = buf;
  for (char& c : s) {
    if (c == '.' && &c != &s[2]) c = ',';  // the decimal separator is a comma
  }
  return s;
}

std::string write_exr(const std::string& path, const ExrImage& image) {
  const size_t pixels = size_t(image.width) * image.height;
  for (const ExrChannel& c : image.channels) {
    const size_t n = c.type == ExrType::kUint ? c.uints.size() : c.values.size();
    if (n != pixels) return path + ": channel " + c.name + " has the wrong number of pixels";
  }
  return write_atomically(path, [&](const std::string& temp) -> std::string {
    try {
      Imf::Header header(image.width, image.height);
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const ExrChannel& c : image.channels)
        header.channels().insert(c.name, Imf::Channel(pixel_type(c.type)));
      if (image.chromaticities != nullptr) {
        const spectral::RgbColorSpace& s = *image.chromaticities;
        Imf::addChromaticities(header, Imf::Chromaticities({float(s.red.x), float(s.red.y)},
                                                           {float(s.green.x), float(s.green.y)},
                                                           {float(s.blue.x), float(s.blue.y)},
                                                           {float(s.white.x), float(s.white.y)}));
      }
      for (const auto& [key, value] : image.string_attributes) {
        header.insert(key, Imf::StringAttribute(value));
      }
      Imf::FrameBuffer fb;
      std::vector<std::vector<Imath::half>> halves;  // the frame buffer must match HALF channels
      halves.reserve(image.channels.size());
      for (const ExrChannel& c : image.channels) {
        if (c.type == ExrType::kUint) {
          fb.insert(c.name, Imf::Slice(Imf::UINT, (char*)c.uints.data(), sizeof(uint32_t),
                                       sizeof(uint32_t) * image.width));
        } else if (c.type == ExrType::kHalf) {
          std::vector<Imath::half>& h = halves.emplace_back(c.values.begin(), c.values.end());
          fb.insert(c.name, Imf::Slice(Imf::HALF, (char*)h.data(), sizeof(Imath::half),
                                       sizeof(Imath::half) * image.width));
        } else {
          fb.insert(c.name, Imf::Slice(Imf::FLOAT, (char*)c.values.data(), sizeof(float),
                                       sizeof(float) * image.width));
        }
      }
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(image.height);
    } catch (const std::exception& e) {
      return std::string("OpenEXR: ") + e.what();
    }
    return {};
  });
}

std::string read_exr(const std::string& path, ExrReadback* out) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    out->width = dw.max.x - dw.min.x + 1;
    out->height = dw.max.y - dw.min.y + 1;
    const size_t pixels = size_t(out->width) * out->height;
    Imf::FrameBuffer fb;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      const std::string name = it.name();
      const Imf::PixelType t = it.channel().type;
      out->types[name] = t == Imf::HALF   ? ExrType::kHalf
                         : t == Imf::UINT ? ExrType::kUint
                                          : ExrType::kFloat;
      if (t == Imf::UINT) {
        auto& v = out->uints[name];
        v.resize(pixels);
        fb.insert(name, Imf::Slice(Imf::UINT, (char*)(v.data() - dw.min.x - dw.min.y * out->width),
                                   sizeof(uint32_t), sizeof(uint32_t) * out->width));
      } else {
        auto& v = out->values[name];
        v.resize(pixels);
        fb.insert(name, Imf::Slice(Imf::FLOAT, (char*)(v.data() - dw.min.x - dw.min.y * out->width),
                                   sizeof(float), sizeof(float) * out->width));
      }
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    for (auto it = file.header().begin(); it != file.header().end(); ++it) {
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
        out->string_attributes[it.name()] = s->value();
      }
    }
    if (Imf::hasChromaticities(file.header())) {
      const Imf::Chromaticities& c = Imf::chromaticities(file.header());
      out->has_chromaticities = true;
      const float v[8] = {c.red.x,  c.red.y,  c.green.x, c.green.y,
                          c.blue.x, c.blue.y, c.white.x, c.white.y};
      for (int i = 0; i < 8; ++i) out->chromaticities[i] = v[i];
    }
  } catch (const std::exception& e) {
    return path + ": OpenEXR: " + e.what();
  }
  return {};
}

}  // namespace spectrast::platform
