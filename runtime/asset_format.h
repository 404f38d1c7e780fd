// The asset pack: what the firmware draws, prepared on the host (tools/pack_assets.cpp) and read
// in place, from flash or from any byte buffer (open_pack, asset_pack.h). Layout version 5,
// documented in docs/firmware.md:
//
//   offset             | record                        | count
//   -------------------+-------------------------------+------------------------------------
//   0                  | PackHeader                    | 1
//   header.meshes      | MeshRecord                    | header.mesh_count
//   header.materials   | MaterialRecord                | header.material_count
//   header.lights      | LightRecord                   | header.light_count
//   header.powers      | PowerRecord (fx::PowerTable)  | header.power_count (>= 1)
//   header.display     | DisplayTables                 | 1
//   mesh.vertices      | PackedVertex                  | mesh.vertex_count
//   mesh.meshlets      | MeshletRecord                 | mesh.meshlet_count
//   mesh.meshlet_vertices  | uint32 (mesh vertex index)  | mesh.meshlet_vertex_count
//   mesh.meshlet_triangles | uint8 x 3 (meshlet-local)   | mesh.meshlet_triangle_bytes / 3
//   header.spectra     | SpectraRecord (optional: 0)   | 1
//   spectra.samples    | SpectralSampleRecord          | spectra.sample_count
//   spectra.irradiance | float (a light's luminance)   | header.light_count
//   spectra.materials  | MaterialSpectraRecord         | header.material_count
//   (material spectra) | float                         | sample_count, or 128 x sample_count
//
// Every field is a little-endian 32-bit word or smaller, every record starts at a multiple of 4
// bytes from the pack's start, and every offset counts from there; `checksum` is FNV-1a (32-bit)
// of every byte after the header. Numbers are in the fixed-point tier's formats
// (spectral/fixed/): colour coefficients Q8.24 in the display's primaries with the exposure folded
// in; a vertex is 12 bytes (PackedVertex): its position on the mesh's grid and its normal in 16
// bits a component.
#pragma once

#include <cstdint>

#include "raster/cluster_cull.h"
#include "spectral/bake.h"
#include "spectral/fixed/power_table.h"

namespace spectrast::runtime {

inline constexpr uint32_t kPackMagic = 0x4b415053u;  // "SPAK" read as a little-endian word
// 2: the scene's animation; 3: 12-byte vertices; 4: the optional spectra (spectrum_bake.h);
// 5: each meshlet's shading-normal cone (lobe_bound.h)
inline constexpr uint32_t kPackVersion = 5;

// Meshlet limits: a meshlet's vertices are transformed into a scratch array of kMeshletVertices
// clip-space vertices, and a triangle's prim number keeps its meshlet-local index in 7 bits.
inline constexpr uint32_t kMeshletVertices = 64;
inline constexpr uint32_t kMeshletTriangles = 124;
// Meshlets a mesh holds at most: a prim number keeps the meshlet in 17 bits (instance_state.h),
// and so does the draw order (draw_order.h).
inline constexpr uint32_t kMaxMeshletsPerMesh = 1u << 17;
inline constexpr uint32_t kMaxPackLights = 8;            // spectral::kMaxLights
inline constexpr int32_t kMaxPositionQ16 = 16384 << 16;  // |coordinate| in Q16.16
// A mesh's grid step is 2^-position_exponent object units, within these (MeshRecord): meshes
// from about 3e-5 to 2e9 units across.
inline constexpr int32_t kMinPositionExponent = -16, kMaxPositionExponent = 30;
inline constexpr uint32_t kNoPower = 0xffffffffu;

struct PackHeader {
  uint32_t magic;        // kPackMagic
  uint32_t version;      // kPackVersion
  uint32_t total_bytes;  // of the whole pack, header included
  uint32_t checksum;     // FNV-1a 32 of bytes [sizeof(PackHeader), total_bytes)
  uint32_t mesh_count, meshes;
  uint32_t material_count, materials;
  uint32_t light_count, lights;
  uint32_t power_count, powers;
  uint32_t display;
  // The scene's own view, for programs that show the pack as prepared: eye, target, up (float,
  // world units), vertical field of view (degrees), near and far planes.
  float eye[3], target[3], up[3];
  float fov_y_deg, z_near, z_far;
  uint32_t width, height;  // the scene's image size (a renderer may take any other)
  // The scene's animation (runtime/animation.h): frames, and the camera's turns about the
  // vertical through the target over them.
  uint32_t animation_frames;  // 1 .. 100000
  float orbit_turns;          // |turns| <= 1000
  uint32_t spectra;  // SpectraRecord, or 0: the pack cannot re-bake (pack_assets --spectra)
};

struct MeshRecord {
  uint32_t vertex_count, vertices;
  uint32_t meshlet_count, meshlets;
  uint32_t meshlet_vertex_count, meshlet_vertices;
  uint32_t meshlet_triangle_bytes, meshlet_triangles;
  float center[3], radius;  // a sphere holding every vertex (object space)
  uint32_t material;        // the scene's material for it (a frame may choose another)
  // Its spin in the animation: turns about a unit axis (world) through `center`.
  float spin_axis[3], spin_turns;
  // The vertices' grid: object position = origin + q 2^-position_exponent (q a PackedVertex's
  // position), the exponent the largest that keeps every |q| <= 32767 (a step within twice the
  // finest 16 bits allow: 3.05e-5 units for a mesh 1.6 units across).
  float origin[3];
  int32_t position_exponent;  // kMinPositionExponent .. kMaxPositionExponent
};

// A vertex in 12 bytes, neither half decoded on the device:
// - the position: the runtime transforms and shades in the mesh's grid space, where q read as
//   Q16.16 is the point (object = origin + 2^(16 - position_exponent) x, a uniform scale the
//   instance's model matrix takes up: instance_state.h). The eye and point lights must then lie
//   within that space's Q16.16 range, +-16384 of its units: about 32,768 times the mesh's
//   half-extent from its centre (26 km for the sequence's spheres of radius 0.8, 33 m for a 2 mm
//   part; a frame beyond is kBadInput);
// - the normal: interpolated as it is and normalised per pixel (normalize_mcu takes any scale),
//   its 16 bits within 3e-5 of the unit direction (the cos^n table's own error is 3.3e-5,
//   power_table.h). Octahedral normals in 4 bytes would save 2 more bytes a vertex at about 20
//   instructions a vertex of every fragment's triangle to decode.
struct PackedVertex {
  int16_t position[3];  // q, on the mesh's grid
  int16_t normal[3];    // the unit normal times 32767, rounded
};
static_assert(sizeof(PackedVertex) == 12);

struct MeshletRecord {
  raster::ClusterBounds bounds;  // object space (cluster_cull.h: cone, sphere, minima)
  float box_min[3], box_max[3];  // its vertices' bounding box, object space (screen boxes)
  uint32_t first_vertex;         // into the mesh's meshlet_vertices
  uint32_t first_triangle_byte;  // into the mesh's meshlet_triangles
  uint32_t vertex_count;         // 1 .. kMeshletVertices
  uint32_t triangle_count;       // 1 .. kMeshletTriangles
  // Every vertex normal n of the meshlet, n / |n| as packed, lies within normal_spread radians
  // of the unit normal_axis; a spread of pi / 2 or more (or a zero normal) bounds nothing
  // (lobe_bound.h).
  float normal_axis[3];
  float normal_spread;
};

// One material's baked coefficients for each of the pack's lights (light_count pairs follow the
// record, each a BakedPairRecord), as spectral/fixed/kernels.h's BakedMaterial holds them.
struct MaterialRecord {
  uint32_t model;         // spectral::Model
  uint32_t specular;      // spectral::BakedSpecular
  uint32_t has_diffuse;   // 0 or 1
  uint32_t shininess_q8;  // Q24.8
  uint32_t power;         // index of its cos^n table, or kNoPower (Lambert)
};
struct BakedPairRecord {
  int32_t kd[3], ks[3];
  int32_t table[spectral::kBakedTableSize][3];  // Fresnel k_s over cos_in (kTable)
};

// A light as the scene placed it (the default a frame may override): its spectrum is baked into
// every material's pairs, so a frame chooses its direction or position and a dimmer only.
struct LightRecord {
  uint32_t type;    // spectral::LightType
  float vector[3];  // directional: towards the light (unit); point: position (world units)
};

// What the device needs to bake the pack's materials against a light spectrum of its own
// (spectrum_bake.h), on the spectral samples the host baked them on (the observer's native grid
// and any lines of the scene's lights). A light's spectrum E_i is scaled so that
// sum_i E_i weight_y = its irradiance, and then, as spectral/bake.h sums them,
//   K_d[c] = sum_i E_i kd_i to_display_i[c]
//   K_s[c] = sum_i E_i ks_i to_display_i[c]
//   K_s(cos_j)[c] = sum_i E_i fresnel[j][i] to_display_i[c]   (cos_j = j / 127, kTable)
// where to_display_i is the sample's XYZ weight through the display's primaries with the
// exposure folded in, as prepare.cpp takes the baked XYZ to Q8.24.
struct SpectraRecord {
  uint32_t sample_count;  // 1 .. spectral::kMaxSamples
  uint32_t samples;       // SpectralSampleRecord x sample_count
  uint32_t irradiance;    // float x light_count: Y of each light as the scene gave it
  uint32_t materials;     // MaterialSpectraRecord x material_count
};
struct SpectralSampleRecord {
  float nm;
  uint32_t kind;        // spectral::SampleKind: kPoint (a value per nm) or kLine (a line's power)
  float weight_y;       // the luminance weight: cmf_y times the step (point), cmf_y (line)
  float to_display[3];  // display RGB per unit of E_i
};
// Offsets of float arrays: k_d_i and the constant k_s_i (sample_count each), and the specular
// term at the table's cosines (kBakedTableSize rows of sample_count; 0 unless kTable).
struct MaterialSpectraRecord {
  uint32_t kd, ks, fresnel;
};

using PowerRecord = spectral::fixed::PowerTable;  // four-byte fields only: read in place
static_assert(sizeof(PowerRecord) == 4 * (3 + spectral::fixed::kPowerIntervals + 1));

// The display packer's tables (boards/firmware/pixel_pack.h): linear i / 4096 to a 16-bit sRGB
// code, and that code quantised to 5 and 6 bits for RGB565 as q << 5 | k.
struct DisplayTables {
  uint16_t srgb[4097], quant5[4097], quant6[4097];
  uint16_t pad;
};

// 2^k, exactly, for -126 <= k <= 127 (a normal float's exponent field).
inline float exp2_int(int32_t k) {
  const uint32_t bits = uint32_t(k + 127) << 23;
  float f;
  __builtin_memcpy(&f, &bits, sizeof f);
  return f;
}

// Coordinate `axis` of a packed position in object units: origin + q 2^-position_exponent.
inline float object_coordinate(const MeshRecord& m, int axis, int16_t q) {
  return m.origin[axis] + float(q) * exp2_int(-m.position_exponent);
}

inline uint32_t material_record_bytes(uint32_t light_count) {
  return uint32_t(sizeof(MaterialRecord) + light_count * sizeof(BakedPairRecord));
}

// FNV-1a, 32-bit, continued over n bytes.
inline uint32_t fnv1a32(uint32_t h, const uint8_t* bytes, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 16777619u;
  return h;
}
inline constexpr uint32_t kFnv32Offset = 2166136261u;

}  // namespace spectrast::runtime
