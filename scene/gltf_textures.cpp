#include "scene/gltf_textures.h"

#include <filesystem>

#include "scene/gltf_accessors.h"
#include "scene/mesh_loader.h"
#include "scene/tinygltf_config.h"

namespace spectrast::scene {
namespace {

// glTF's sampler enums (the OpenGL values, glTF 2.0 section 5.26).
constexpr int kNearest = 9728, kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648, kRepeat = 10497;

spectral::TextureWrap wrap_of(int mode, const std::string& where, const GltfPlace& at) {
  switch (mode) {
    case kRepeat:
      return spectral::TextureWrap::kRepeat;
    case kClampToEdge:
      return spectral::TextureWrap::kClampToEdge;
    case kMirroredRepeat:
      return spectral::TextureWrap::kMirroredRepeat;
    default:
      at.fail(where, "expected 33071, 33648 or 10497 (CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT)");
  }
}

// glTF leaves an absent filter to the viewer; this one takes LINEAR and LINEAR_MIPMAP_LINEAR.
spectral::TextureSampler sampler_of(const tinygltf::Sampler& s, const std::string& where,
                                    const GltfPlace& at) {
  spectral::TextureSampler out;
  out.wrap_s = wrap_of(s.wrapS, where + ".wrapS", at);
  out.wrap_t = wrap_of(s.wrapT, where + ".wrapT", at);
  if (s.magFilter == kNearest) {
    out.mag = spectral::TextureFilter::kNearest;
  } else if (s.magFilter != kLinear && s.magFilter != -1) {
    at.fail(where + ".magFilter", "expected 9728 or 9729 (NEAREST, LINEAR)");
  }
  switch (s.minFilter) {
    case -1:
    case kLinearMipmapLinear:
      break;
    case kNearest:
    case kLinear:
      out.mip = spectral::MipFilter::kNone;
      out.min = s.minFilter == kNearest ? spectral::TextureFilter::kNearest
                                        : spectral::TextureFilter::kLinear;
      break;
    case kNearestMipmapNearest:
    case kLinearMipmapNearest:
      out.mip = spectral::MipFilter::kNearest;
      out.min = s.minFilter == kNearestMipmapNearest ? spectral::TextureFilter::kNearest
                                                     : spectral::TextureFilter::kLinear;
      break;
    case kNearestMipmapLinear:
      out.min = spectral::TextureFilter::kNearest;
      break;
    default:
      at.fail(where + ".minFilter", "expected one of 9728, 9729, 9984, 9985, 9986, 9987");
  }
  return out;
}

std::string buffer_view_bytes(const tinygltf::Model& m, int view, const std::string& where,
                              const GltfPlace& at) {
  if (view < 0 || view >= int(m.bufferViews.size()))
    at.fail(where + ".bufferView", "no bufferView " + std::to_string(view));
  const tinygltf::BufferView& bv = m.bufferViews[size_t(view)];
  const std::string vw = gltf_at("bufferViews", size_t(view));
  if (bv.buffer < 0 || bv.buffer >= int(m.buffers.size()))
    at.fail(vw, "no buffer " + std::to_string(bv.buffer));
  const tinygltf::Buffer& b = m.buffers[size_t(bv.buffer)];
  if (bv.byteOffset > b.data.size() || bv.byteLength > b.data.size() - bv.byteOffset)
    at.fail(vw, "its bytes lie past its buffer's " + std::to_string(b.data.size()));
  const auto* first = reinterpret_cast<const char*>(b.data.data()) + bv.byteOffset;
  return std::string(first, bv.byteLength);
}

}  // namespace

GltfTexture gltf_texture(const tinygltf::Model& m, int index, int texcoord,
                         const std::string& where,
                         const std::map<int, std::string>& data_uri_images, const GltfPlace& at) {
  if (index < 0 || index >= int(m.textures.size()))
    at.fail(where + ".index", "no texture " + std::to_string(index));
  if (texcoord < 0 || texcoord > 7) at.fail(where + ".texCoord", "expected 0 to 7");
  const tinygltf::Texture& t = m.textures[size_t(index)];
  const std::string tw = gltf_at("textures", size_t(index));
  GltfTexture out;
  out.texcoord = texcoord;
  if (t.sampler >= 0) {
    if (t.sampler >= int(m.samplers.size()))
      at.fail(tw + ".sampler", "no sampler " + std::to_string(t.sampler));
    out.sampler =
        sampler_of(m.samplers[size_t(t.sampler)], gltf_at("samplers", size_t(t.sampler)), at);
  }
  if (t.source < 0 || t.source >= int(m.images.size()))
    at.fail(tw + ".source", "no image " + std::to_string(t.source));
  const tinygltf::Image& image = m.images[size_t(t.source)];
  out.image = gltf_at("images", size_t(t.source));
  if (image.bufferView >= 0) {
    out.bytes = buffer_view_bytes(m, image.bufferView, out.image, at);
  } else if (const auto d = data_uri_images.find(t.source); d != data_uri_images.end()) {
    out.bytes = d->second;
  } else if (!image.uri.empty()) {
    if (!at.files) at.fail(out.image + ".uri", "the image is in another file");
    const std::filesystem::path dir = std::filesystem::path(at.file).parent_path();
    const std::string file = (dir / image.uri).string();
    out.bytes = read_mesh_file(file, "image", at.json_path, at.r);
  } else {
    at.fail(out.image, "no image bytes (expected a bufferView or a uri)");
  }
  return out;
}

}  // namespace spectrast::scene
