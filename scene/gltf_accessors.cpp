#include "scene/gltf_accessors.h"

#include <cmath>
#include <cstring>

#include "scene/tinygltf_config.h"

namespace spectrast::scene {

// Accessor `index` of element `type` (TINYGLTF_TYPE_*) checked against its buffer view and
// buffer: the address of element i is base + i * stride.
GltfAccessors::View GltfAccessors::view(int index, int type, const std::string& where) const {
  if (index < 0 || index >= int(m_.accessors.size()))
    fail(where, "no accessor " + std::to_string(index));
  const tinygltf::Accessor& a = m_.accessors[size_t(index)];
  const std::string aw = where + " (" + gltf_at("accessors", size_t(index)) + ")";
  if (a.sparse.isSparse) fail(aw, "sparse accessors are not supported");
  if (a.type != type) fail(aw, "expected element type " + std::to_string(type));
  const int component_bytes = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  if (component_bytes <= 0) fail(aw, "unknown componentType");
  const size_t element =
      size_t(component_bytes) * size_t(tinygltf::GetNumComponentsInType(uint32_t(type)));
  if (a.bufferView < 0 || a.bufferView >= int(m_.bufferViews.size()))
    fail(aw, "no bufferView " + std::to_string(a.bufferView));
  const tinygltf::BufferView& bv = m_.bufferViews[size_t(a.bufferView)];
  const std::string vw = gltf_at("bufferViews", size_t(a.bufferView));
  if (bv.buffer < 0 || bv.buffer >= int(m_.buffers.size()))
    fail(vw, "no buffer " + std::to_string(bv.buffer));
  const tinygltf::Buffer& b = m_.buffers[size_t(bv.buffer)];
  if (bv.byteOffset > b.data.size() || bv.byteLength > b.data.size() - bv.byteOffset)
    fail(vw, "its bytes lie past its buffer's " + std::to_string(b.data.size()));
  const size_t stride = bv.byteStride != 0 ? bv.byteStride : element;
  if (stride < element) fail(vw, "byteStride below the element's size");
  if (a.count > kGltfMaxVertices * 3) fail(aw, "more than 2^26 vertices");
  if (a.count > 0 && (a.byteOffset > bv.byteLength ||
                      (a.count - 1) * stride + element > bv.byteLength - a.byteOffset)) {
    fail(aw, "its elements lie past its bufferView's " + std::to_string(bv.byteLength) + " bytes");
  }
  return {b.data.data() + bv.byteOffset + a.byteOffset, stride, a.count, a.componentType};
}

std::vector<glm::dvec3> GltfAccessors::vec3s(int index, const std::string& where,
                                             bool finite) const {
  const View v = view(index, TINYGLTF_TYPE_VEC3, where);
  if (v.component != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(where, "expected float components (KHR_mesh_quantization is not supported)");
  std::vector<glm::dvec3> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    float f[3];
    std::memcpy(f, v.base + i * v.stride, sizeof f);
    if (finite && (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2])))
      fail(where, "element " + std::to_string(i) + " is not finite");
    out[i] = {f[0], f[1], f[2]};
  }
  return out;
}

std::vector<glm::dvec2> GltfAccessors::texcoords(int index, const std::string& where) const {
  const View v = view(index, TINYGLTF_TYPE_VEC2, where);
  const tinygltf::Accessor& a = m_.accessors[size_t(index)];
  const bool normalized_int =
      a.normalized && (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                       v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (v.component != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized_int)
    fail(where, "expected float, or normalized unsigned byte or short components");
  std::vector<glm::dvec2> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* p = v.base + i * v.stride;
    if (v.component == TINYGLTF_COMPONENT_TYPE_FLOAT) {
      float f[2];
      std::memcpy(f, p, sizeof f);
      if (!std::isfinite(f[0]) || !std::isfinite(f[1]))
        fail(where, "element " + std::to_string(i) + " is not finite");
      out[i] = {f[0], f[1]};
    } else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
      out[i] = {p[0] / 255.0, p[1] / 255.0};
    } else {
      uint16_t q[2];
      std::memcpy(q, p, sizeof q);
      out[i] = {q[0] / 65535.0, q[1] / 65535.0};
    }
  }
  return out;
}

std::vector<uint32_t> GltfAccessors::indices(int index, size_t vertices,
                                             const std::string& where) const {
  const View v = view(index, TINYGLTF_TYPE_SCALAR, where);
  std::vector<uint32_t> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* p = v.base + i * v.stride;
    uint32_t k = 0;
    if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
      k = *p;
    } else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      uint16_t s;
      std::memcpy(&s, p, 2);
      k = s;
    } else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      std::memcpy(&k, p, 4);
    } else {
      fail(where, "expected unsigned byte, short or int indices");
    }
    if (k >= vertices)
      fail(where, "index " + std::to_string(k) + " (element " + std::to_string(i) +
                      ") past the primitive's " + std::to_string(vertices) + " vertices");
    out[i] = k;
  }
  return out;
}

std::vector<uint32_t> triangle_corners(int mode, const std::vector<uint32_t>& c) {
  std::vector<uint32_t> t;
  if (mode == kGltfTriangles) {
    t.assign(c.begin(), c.begin() + std::ptrdiff_t(c.size() / 3 * 3));
  } else if (mode == kGltfTriangleStrip) {
    for (size_t i = 2; i < c.size(); ++i) {
      if (i % 2 == 0)
        t.insert(t.end(), {c[i - 2], c[i - 1], c[i]});
      else
        t.insert(t.end(), {c[i - 1], c[i - 2], c[i]});
    }
  } else {
    for (size_t i = 2; i < c.size(); ++i) t.insert(t.end(), {c[0], c[i - 1], c[i]});
  }
  return t;
}

}  // namespace spectrast::scene
