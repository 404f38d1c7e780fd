// An asset pack opened in place: open() checks every header, offset, count, index and range of
// the layout (asset_format.h) once, so the frame loop reads it without a check of its own. A
// buffer that is truncated, of another version, corrupt, or holds an index out of range gets a
// PackError and leaves the pack empty: never a crash, never a frame drawn from it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/asset_format.h"

namespace spectrast::runtime {

enum class PackError : uint8_t {
  kOk,
  kTooSmall,    // shorter than a header
  kMisaligned,  // the buffer does not start at a multiple of 4 bytes
  kBadMagic,    // not an asset pack
  kVersion,     // a layout version this runtime does not read
  kTruncated,   // shorter than the header says
  kChecksum,    // the bytes after the header are not the ones packed
  kLayout,      // a section lies outside the pack or off a 4-byte boundary
  kIndexRange,  // an index points past what it indexes
  kValueRange,  // a number outside its format's range (positions, models, table shifts)
};

const char* to_string(PackError error);

// One mesh's arrays, inside the pack.
struct MeshView {
  const MeshRecord* record;
  const PackedVertex* vertices;
  const MeshletRecord* meshlets;
  const uint32_t* meshlet_vertices;
  const uint8_t* meshlet_triangles;
};

class AssetPack {
 public:
  // `bytes` must stay valid (and unchanged) while the pack is used: nothing is copied.
  PackError open(const void* bytes, size_t size);
  bool is_open() const { return base_ != nullptr; }

  const PackHeader& header() const { return *header_; }
  uint32_t mesh_count() const { return header_->mesh_count; }
  uint32_t material_count() const { return header_->material_count; }
  uint32_t light_count() const { return header_->light_count; }
  MeshView mesh(uint32_t index) const;
  const MaterialRecord& material(uint32_t index) const;
  const BakedPairRecord* pairs(uint32_t material) const;  // light_count() of them
  const LightRecord& light(uint32_t index) const;
  const PowerRecord& power(uint32_t index) const;
  const DisplayTables& display() const;

  // The spectra a device re-bake needs (asset_format.h's SpectraRecord), when packed.
  bool has_spectra() const { return header_->spectra != 0; }
  const SpectraRecord& spectra() const;  // has_spectra() only, as the rest of this group
  const SpectralSampleRecord* spectral_samples() const;  // spectra().sample_count of them
  float light_irradiance(uint32_t light) const;
  const MaterialSpectraRecord& material_spectra(uint32_t material) const;
  const float* floats(uint32_t offset) const;  // an array of the spectra's records

 private:
  template <class T>
  const T* at(uint32_t offset) const {
    return reinterpret_cast<const T*>(base_ + offset);
  }
  PackError check_mesh(const MeshRecord& m) const;
  PackError check_material(uint32_t index) const;
  PackError check_spectra() const;
  bool floats_finite(uint32_t offset, uint32_t count) const;
  static bool animation_ok(const PackHeader& h);
  static bool spin_ok(const MeshRecord& m);

  const uint8_t* base_ = nullptr;
  const PackHeader* header_ = nullptr;
};

}  // namespace spectrast::runtime
