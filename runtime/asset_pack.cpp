#include "runtime/asset_pack.h"

#include "raster/snap.h"
#include "runtime/lobe_bound.h"

namespace spectrast::runtime {
namespace {

// [offset, offset + count * size) inside [sizeof(PackHeader), total), offset a multiple of 4.
// In 64 bits: count * size of two 32-bit numbers cannot wrap.
bool section_ok(uint32_t offset, uint64_t count, uint64_t size, uint32_t total) {
  if (offset % 4 != 0 || offset < sizeof(PackHeader)) return false;
  return uint64_t{offset} + count * size <= total;
}

}  // namespace

const char* to_string(PackError error) {
  switch (error) {
    case PackError::kOk:
      return "ok";
    case PackError::kTooSmall:
      return "shorter than an asset pack header";
    case PackError::kMisaligned:
      return "the buffer does not start at a multiple of 4 bytes";
    case PackError::kBadMagic:
      return "not an asset pack (magic is not SPAK)";
    case PackError::kVersion:
      return "an asset pack layout version this runtime does not read";
    case PackError::kTruncated:
      return "shorter than its header says (truncated)";
    case PackError::kChecksum:
      return "checksum mismatch (the bytes are not the ones packed)";
    case PackError::kLayout:
      return "a section lies outside the pack or off a 4-byte boundary";
    case PackError::kIndexRange:
      return "an index points past what it indexes";
    case PackError::kValueRange:
      return "a value outside its format's range";
  }
  return "unknown";
}

PackError AssetPack::check_mesh(const MeshRecord& m) const {
  const uint32_t total = header_->total_bytes;
  if (!section_ok(m.vertices, m.vertex_count, sizeof(PackedVertex), total) ||
      !section_ok(m.meshlets, m.meshlet_count, sizeof(MeshletRecord), total) ||
      !section_ok(m.meshlet_vertices, m.meshlet_vertex_count, 4, total) ||
      !section_ok(m.meshlet_triangles, m.meshlet_triangle_bytes, 1, total)) {
    return PackError::kLayout;
  }
  // A prim number keeps the meshlet in 17 bits (renderer.cpp).
  if (m.vertex_count == 0 || m.meshlet_count == 0 || m.meshlet_count >= kMaxMeshletsPerMesh)
    return PackError::kValueRange;
  // Any 16-bit position and normal is one (a zero normal shades black); the grid must be one a
  // float holds, inside the range the vertex stage's matrices take.
  if (m.position_exponent < kMinPositionExponent || m.position_exponent > kMaxPositionExponent)
    return PackError::kValueRange;
  for (int k = 0; k < 3; ++k) {
    const float o = m.origin[k] < 0 ? -m.origin[k] : m.origin[k];
    if (!(o <= 16384.0f)) return PackError::kValueRange;  // also NaN
  }
  const PackedVertex* v = at<PackedVertex>(m.vertices);
  const uint32_t* mv = at<uint32_t>(m.meshlet_vertices);
  for (uint32_t i = 0; i < m.meshlet_vertex_count; ++i)
    if (mv[i] >= m.vertex_count) return PackError::kIndexRange;
  const MeshletRecord* ml = at<MeshletRecord>(m.meshlets);
  const uint8_t* tri = at<uint8_t>(m.meshlet_triangles);
  for (uint32_t i = 0; i < m.meshlet_count; ++i) {
    const MeshletRecord& r = ml[i];
    if (r.vertex_count == 0 || r.vertex_count > kMeshletVertices || r.triangle_count == 0 ||
        r.triangle_count > kMeshletTriangles) {
      return PackError::kValueRange;
    }
    if (uint64_t{r.first_vertex} + r.vertex_count > m.meshlet_vertex_count ||
        uint64_t{r.first_triangle_byte} + 3 * r.triangle_count > m.meshlet_triangle_bytes) {
      return PackError::kIndexRange;
    }
    for (uint32_t k = 0; k < 3 * r.triangle_count; ++k)
      if (tri[r.first_triangle_byte + k] >= r.vertex_count) return PackError::kIndexRange;
    // The box must hold the vertices as the vertex stage reads them, or a visible meshlet could
    // be left out of a strip (NaN fails every comparison); the normal cone their normals, or a
    // lit pixel could be shaded without its lobe (lobe_bound.h).
    const float* a = r.normal_axis;
    const float axis2 = (a[0] * a[0] + a[1] * a[1]) + a[2] * a[2];
    if (!(r.normal_spread >= 0.0f) || !(axis2 >= 0.99999f && axis2 <= 1.00001f))
      return PackError::kValueRange;
    const bool bounded = r.normal_spread < kHalfPi;
    const float least = __builtin_cosf(r.normal_spread + kConeToleranceRad);
    for (uint32_t k = 0; k < r.vertex_count; ++k) {
      const PackedVertex& pv = v[mv[r.first_vertex + k]];
      for (int c = 0; c < 3; ++c) {
        const float p = object_coordinate(m, c, pv.position[c]);
        if (!(p >= r.box_min[c] && p <= r.box_max[c])) return PackError::kValueRange;
      }
      const float n[3] = {float(pv.normal[0]), float(pv.normal[1]), float(pv.normal[2])};
      const float dot = (n[0] * a[0] + n[1] * a[1]) + n[2] * a[2];
      const float len = __builtin_sqrtf((n[0] * n[0] + n[1] * n[1]) + n[2] * n[2]);
      if (bounded && !(len > 0.0f && dot >= least * len)) return PackError::kValueRange;
    }
  }
  return PackError::kOk;
}

// The view and the animation a program builds frames from (animation.h): finite, a field of view
// and depth range a projection can take, an orbit and spins of at most 1000 turns about unit axes.
bool AssetPack::animation_ok(const PackHeader& h) {
  const auto finite = raster::is_finite;
  for (int k = 0; k < 3; ++k)
    if (!finite(h.eye[k]) || !finite(h.target[k]) || !finite(h.up[k])) return false;
  const float orbit = h.orbit_turns < 0 ? -h.orbit_turns : h.orbit_turns;
  return h.fov_y_deg > 0 && h.fov_y_deg < 180 && h.z_near > 0 && h.z_far > h.z_near &&
         finite(h.z_far) && h.animation_frames >= 1 && h.animation_frames <= 100000 &&
         orbit <= 1000;
}

bool AssetPack::spin_ok(const MeshRecord& m) {
  const float turns = m.spin_turns < 0 ? -m.spin_turns : m.spin_turns;
  const float a2 = (m.spin_axis[0] * m.spin_axis[0] + m.spin_axis[1] * m.spin_axis[1]) +
                   m.spin_axis[2] * m.spin_axis[2];
  return turns <= 1000 && a2 > 0.999f && a2 < 1.001f;
}

PackError AssetPack::check_material(uint32_t index) const {
  const MaterialRecord& m = material(index);
  if (m.model > uint32_t(spectral::Model::kBlinn) ||
      m.specular > uint32_t(spectral::BakedSpecular::kTable) || m.has_diffuse > 1 ||
      m.shininess_q8 == 0) {
    return PackError::kValueRange;
  }
  const bool needs_power = m.specular != uint32_t(spectral::BakedSpecular::kNone) &&
                           m.model != uint32_t(spectral::Model::kLambert);
  if (needs_power && m.power >= header_->power_count) return PackError::kIndexRange;
  if (!needs_power && m.power != kNoPower && m.power >= header_->power_count)
    return PackError::kIndexRange;
  return PackError::kOk;
}

// Every float of [offset, offset + 4 count) is finite (the section already checked).
bool AssetPack::floats_finite(uint32_t offset, uint32_t count) const {
  const float* f = at<float>(offset);
  for (uint32_t i = 0; i < count; ++i)
    if (!raster::is_finite(f[i])) return false;
  return true;
}

// The optional spectra (asset_format.h's SpectraRecord): every array inside the pack, the sample
// kinds a bake sums, every number finite, and a Fresnel table exactly for kTable materials.
PackError AssetPack::check_spectra() const {
  const PackHeader& h = *header_;
  const uint32_t total = h.total_bytes;
  if (!section_ok(h.spectra, 1, sizeof(SpectraRecord), total)) return PackError::kLayout;
  const SpectraRecord& s = spectra();
  const uint32_t n = s.sample_count;
  if (n == 0 || n > spectral::kMaxSamples) return PackError::kValueRange;
  if (!section_ok(s.samples, n, sizeof(SpectralSampleRecord), total) ||
      !section_ok(s.irradiance, h.light_count, sizeof(float), total) ||
      !section_ok(s.materials, h.material_count, sizeof(MaterialSpectraRecord), total)) {
    return PackError::kLayout;
  }
  const auto finite = raster::is_finite;
  for (uint32_t i = 0; i < n; ++i) {
    const SpectralSampleRecord& r = spectral_samples()[i];
    if ((r.kind != uint32_t(spectral::SampleKind::kPoint) &&
         r.kind != uint32_t(spectral::SampleKind::kLine)) ||
        !finite(r.nm) || !finite(r.weight_y) || !finite(r.to_display[0]) ||
        !finite(r.to_display[1]) || !finite(r.to_display[2])) {
      return PackError::kValueRange;
    }
  }
  if (!floats_finite(s.irradiance, h.light_count)) return PackError::kValueRange;
  const uint32_t rows = spectral::kBakedTableSize;
  for (uint32_t m = 0; m < h.material_count; ++m) {
    const MaterialSpectraRecord& r = material_spectra(m);
    const bool table = material(m).specular == uint32_t(spectral::BakedSpecular::kTable);
    if (!section_ok(r.kd, n, 4, total) || !section_ok(r.ks, n, 4, total) ||
        (table && !section_ok(r.fresnel, uint64_t{rows} * n, 4, total)) ||
        (!table && r.fresnel != 0)) {
      return PackError::kLayout;
    }
    if (!floats_finite(r.kd, n) || !floats_finite(r.ks, n) ||
        (table && !floats_finite(r.fresnel, rows * n))) {
      return PackError::kValueRange;
    }
  }
  return PackError::kOk;
}

PackError AssetPack::open(const void* bytes, size_t size) {
  base_ = nullptr;
  header_ = nullptr;
  if (size < sizeof(PackHeader)) return PackError::kTooSmall;
  if (reinterpret_cast<uintptr_t>(bytes) % 4 != 0) return PackError::kMisaligned;
  const auto* base = static_cast<const uint8_t*>(bytes);
  const auto* h = reinterpret_cast<const PackHeader*>(base);
  if (h->magic != kPackMagic) return PackError::kBadMagic;
  if (h->version != kPackVersion) return PackError::kVersion;
  if (h->total_bytes < sizeof(PackHeader) || h->total_bytes > size) return PackError::kTruncated;
  const uint32_t body = h->total_bytes - uint32_t(sizeof(PackHeader));
  if (fnv1a32(kFnv32Offset, base + sizeof(PackHeader), body) != h->checksum)
    return PackError::kChecksum;
  const uint32_t total = h->total_bytes;
  if (h->light_count == 0 || h->light_count > kMaxPackLights || h->mesh_count == 0 ||
      h->material_count == 0 || h->power_count == 0 || !animation_ok(*h)) {
    return PackError::kValueRange;
  }
  if (!section_ok(h->meshes, h->mesh_count, sizeof(MeshRecord), total) ||
      !section_ok(h->materials, h->material_count, material_record_bytes(h->light_count), total) ||
      !section_ok(h->lights, h->light_count, sizeof(LightRecord), total) ||
      !section_ok(h->powers, h->power_count, sizeof(PowerRecord), total) ||
      !section_ok(h->display, 1, sizeof(DisplayTables), total)) {
    return PackError::kLayout;
  }
  base_ = base;
  header_ = h;
  PackError e = PackError::kOk;
  for (uint32_t i = 0; i < h->mesh_count && e == PackError::kOk; ++i) {
    e = check_mesh(at<MeshRecord>(h->meshes)[i]);
    if (e == PackError::kOk && at<MeshRecord>(h->meshes)[i].material >= h->material_count)
      e = PackError::kIndexRange;
    if (e == PackError::kOk && !spin_ok(at<MeshRecord>(h->meshes)[i])) e = PackError::kValueRange;
  }
  for (uint32_t i = 0; i < h->material_count && e == PackError::kOk; ++i) e = check_material(i);
  for (uint32_t i = 0; i < h->light_count && e == PackError::kOk; ++i)
    if (light(i).type > uint32_t(spectral::LightType::kPoint)) e = PackError::kValueRange;
  for (uint32_t i = 0; i < h->power_count && e == PackError::kOk; ++i) {
    const PowerRecord& p = power(i);
    if (p.shift < 0 || p.shift > 63 || p.lo < 0 || p.lo > (1 << 30)) e = PackError::kValueRange;
    // cos^n in Q2.30 lies in [0, 1], so power_of's differences of neighbours cannot overflow.
    for (uint32_t k = 0; k <= spectral::fixed::kPowerIntervals && e == PackError::kOk; ++k)
      if (p.value[k] < 0 || p.value[k] > (1 << 30)) e = PackError::kValueRange;
  }
  if (e == PackError::kOk && h->spectra != 0) e = check_spectra();
  if (e != PackError::kOk) {
    base_ = nullptr;
    header_ = nullptr;
  }
  return e;
}

MeshView AssetPack::mesh(uint32_t index) const {
  const MeshRecord& m = at<MeshRecord>(header_->meshes)[index];
  return {&m, at<PackedVertex>(m.vertices), at<MeshletRecord>(m.meshlets),
          at<uint32_t>(m.meshlet_vertices), at<uint8_t>(m.meshlet_triangles)};
}

const MaterialRecord& AssetPack::material(uint32_t index) const {
  return *at<MaterialRecord>(header_->materials +
                             index * material_record_bytes(header_->light_count));
}

const BakedPairRecord* AssetPack::pairs(uint32_t material_index) const {
  return reinterpret_cast<const BakedPairRecord*>(&material(material_index) + 1);
}

const LightRecord& AssetPack::light(uint32_t index) const {
  return at<LightRecord>(header_->lights)[index];
}

const PowerRecord& AssetPack::power(uint32_t index) const {
  return at<PowerRecord>(header_->powers)[index];
}

const DisplayTables& AssetPack::display() const {
  return *at<DisplayTables>(header_->display);
}

const SpectraRecord& AssetPack::spectra() const {
  return *at<SpectraRecord>(header_->spectra);
}

const SpectralSampleRecord* AssetPack::spectral_samples() const {
  return at<SpectralSampleRecord>(spectra().samples);
}

float AssetPack::light_irradiance(uint32_t light) const {
  return at<float>(spectra().irradiance)[light];
}

const MaterialSpectraRecord& AssetPack::material_spectra(uint32_t material) const {
  return at<MaterialSpectraRecord>(spectra().materials)[material];
}

const float* AssetPack::floats(uint32_t offset) const {
  return at<float>(offset);
}

}  // namespace spectrast::runtime
