#include "tools/asset_packer.h"

#include <meshoptimizer.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "platform/pixel_layout.h"
#include "raster/cluster_cull.h"
#include "runtime/asset_format.h"
#include "scene/renderer.h"
#include "spectral/color_space.h"
#include "tools/pack_spectra.h"
#include "tools/pack_writer.h"

namespace spectrast::tools {
namespace {

namespace fx = spectral::fixed;
using runtime::kMeshletTriangles;
using runtime::kMeshletVertices;

// The mesh's grid (MeshRecord::origin, position_exponent): centred on its box, the finest step
// 2^-e that keeps every |q| <= 32767.
struct Grid {
  float origin[3];
  int32_t exponent;
};
Grid grid_of(const scene::Scene& s, const geometry::Mesh& mesh) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const glm::vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], double(p[k])), hi[k] = std::max(hi[k], double(p[k]));
  }
  Grid g{};
  double reach = 0;
  for (int k = 0; k < 3; ++k) {
    g.origin[k] = float(0.5 * (lo[k] + hi[k]));
    if (!(std::fabs(g.origin[k]) <= 16384.0))
      throw scene::SceneError(s.path + ": a mesh lies beyond +-16384 units");
    reach = std::max({reach, std::fabs(hi[k] - g.origin[k]), std::fabs(lo[k] - g.origin[k])});
  }
  g.exponent = runtime::kMaxPositionExponent;
  while (g.exponent > runtime::kMinPositionExponent && std::ldexp(reach, g.exponent) > 32767.0)
    --g.exponent;
  if (std::ldexp(reach, g.exponent) > 32767.0)
    throw scene::SceneError(s.path + ": a mesh is too large for a 16-bit grid");
  return g;
}

// The cone that holds a meshlet's vertex normals as packed (MeshletRecord::normal_axis,
// normal_spread): about an axis found from their mean direction (below), out to the farthest
// normal, a millionth of a radian wider for the float arithmetic that checks it
// (asset_pack.cpp). A zero normal, or normals with no mean, bound nothing (a spread of pi).
void normal_cone(const std::vector<runtime::PackedVertex>& vertices, const uint32_t* local,
                 uint32_t count, runtime::MeshletRecord* r) {
  std::vector<glm::dvec3> units;  // the normals as unit vectors, each made once
  glm::dvec3 axis(0.0);
  for (uint32_t v = 0; v < count; ++v) {
    const int16_t* n = vertices[local[v]].normal;
    const glm::dvec3 d(n[0], n[1], n[2]);
    if (glm::length(d) == 0.0) break;  // a zero normal: no bound
    units.push_back(d / glm::length(d));
    axis += units.back();
  }
  if (units.size() != count || glm::length(axis) == 0.0) {
    r->normal_axis[0] = r->normal_axis[1] = 0.0f, r->normal_axis[2] = 1.0f;
    r->normal_spread = float(M_PI);
    return;
  }
  axis /= glm::length(axis);
  // The farthest normal from the axis, and its angle.
  glm::dvec3 far = axis;
  const auto farthest = [&] {
    double least = 2;
    for (const glm::dvec3& u : units)
      if (const double c = glm::dot(u, axis); c < least) least = c, far = u;
    return std::acos(std::clamp(least, -1.0, 1.0));
  };
  // From the mean, steps towards the farthest normal that shrink (Badoiu and Clarkson's
  // iteration for the smallest enclosing ball, on the sphere): a narrower cone where the normals
  // are not spread evenly about their mean. Any axis gives a true bound; the best one seen is
  // kept.
  glm::dvec3 best_axis = axis;
  double best = farthest();
  for (int step = 1; step <= 64; ++step) {
    axis += (far - axis) / double(step + 1);
    axis /= glm::length(axis);
    if (const double spread = farthest(); spread < best) best = spread, best_axis = axis;
  }
  for (int k = 0; k < 3; ++k) r->normal_axis[k] = float(best_axis[k]);
  r->normal_spread = float(best + 1e-6);
}

runtime::MeshRecord pack_mesh(const scene::Scene& s, const scene::Object& o, PackWriter& w) {
  const geometry::Mesh& mesh = o.mesh;
  std::vector<uint32_t> indices(mesh.indices);
  meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(),
                              mesh.positions.size());
  const Grid grid = grid_of(s, mesh);
  runtime::MeshRecord rec{};
  for (int k = 0; k < 3; ++k) rec.origin[k] = grid.origin[k];
  rec.position_exponent = grid.exponent;
  std::vector<runtime::PackedVertex> vertices(mesh.positions.size());
  // What the runtime transforms: the grid's positions back in object units (object_coordinate).
  std::vector<float> decoded(3 * mesh.positions.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const float length = glm::length(mesh.normals[i]);
    const glm::vec3 n = length > 0 ? mesh.normals[i] / length : glm::vec3(0);
    for (int k = 0; k < 3; ++k) {
      const double q =
          std::nearbyint(std::ldexp(double(mesh.positions[i][k]) - grid.origin[k], grid.exponent));
      vertices[i].position[k] = int16_t(std::clamp(q, -32767.0, 32767.0));
      vertices[i].normal[k] = int16_t(std::lround(std::clamp(double(n[k]), -1.0, 1.0) * 32767.0));
      decoded[3 * i + k] = runtime::object_coordinate(rec, k, vertices[i].position[k]);
    }
  }
  const size_t max_meshlets =
      meshopt_buildMeshletsBound(indices.size(), kMeshletVertices, kMeshletTriangles);
  std::vector<meshopt_Meshlet> meshlets(max_meshlets);
  std::vector<uint32_t> meshlet_vertices(max_meshlets * kMeshletVertices);
  std::vector<uint8_t> meshlet_triangles(max_meshlets * kMeshletTriangles * 3);
  const size_t count = meshopt_buildMeshlets(
      meshlets.data(), meshlet_vertices.data(), meshlet_triangles.data(), indices.data(),
      indices.size(), &mesh.positions[0].x, mesh.positions.size(), sizeof(glm::vec3),
      kMeshletVertices, kMeshletTriangles, 0.5f);
  meshlets.resize(count);
  std::vector<runtime::MeshletRecord> records;
  std::vector<uint32_t> all_vertices;
  std::vector<uint8_t> all_triangles;
  const auto* xyz = reinterpret_cast<const float(*)[3]>(decoded.data());
  for (const meshopt_Meshlet& m : meshlets) {
    runtime::MeshletRecord r{};
    std::vector<uint32_t> triangle_indices;  // mesh vertex numbers, for cluster_bounds
    for (uint32_t k = 0; k < 3 * m.triangle_count; ++k) {
      const uint8_t local = meshlet_triangles[m.triangle_offset + k];
      triangle_indices.push_back(meshlet_vertices[m.vertex_offset + local]);
    }
    r.bounds = raster::cluster_bounds(xyz, triangle_indices.data(), 0, m.triangle_count);
    for (int c = 0; c < 3; ++c) r.box_min[c] = 3.0e38f, r.box_max[c] = -3.0e38f;
    for (uint32_t v = 0; v < m.vertex_count; ++v) {
      for (int c = 0; c < 3; ++c) {
        const float p = xyz[meshlet_vertices[m.vertex_offset + v]][c];
        r.box_min[c] = p < r.box_min[c] ? p : r.box_min[c];
        r.box_max[c] = p > r.box_max[c] ? p : r.box_max[c];
      }
    }
    normal_cone(vertices, &meshlet_vertices[m.vertex_offset], m.vertex_count, &r);
    r.first_vertex = uint32_t(all_vertices.size());
    r.first_triangle_byte = uint32_t(all_triangles.size());
    r.vertex_count = m.vertex_count;
    r.triangle_count = m.triangle_count;
    all_vertices.insert(all_vertices.end(), &meshlet_vertices[m.vertex_offset],
                        &meshlet_vertices[m.vertex_offset] + m.vertex_count);
    all_triangles.insert(all_triangles.end(), &meshlet_triangles[m.triangle_offset],
                         &meshlet_triangles[m.triangle_offset] + 3 * m.triangle_count);
    records.push_back(r);
  }
  rec.vertex_count = uint32_t(vertices.size());
  rec.vertices = w.append(vertices);
  rec.meshlet_count = uint32_t(records.size());
  rec.meshlets = w.append(records);
  rec.meshlet_vertex_count = uint32_t(all_vertices.size());
  rec.meshlet_vertices = w.append(all_vertices);
  rec.meshlet_triangle_bytes = uint32_t(all_triangles.size());
  rec.meshlet_triangles = w.append(all_triangles);
  const raster::ClusterBounds whole =
      raster::cluster_bounds(xyz, indices.data(), 0, uint32_t(indices.size() / 3));
  for (int k = 0; k < 3; ++k) rec.center[k] = whole.center[k];
  rec.radius = whole.radius;
  rec.material = o.material;
  for (int k = 0; k < 3; ++k) rec.spin_axis[k] = o.spin.axis[k];
  rec.spin_turns = float(o.spin.turns);
  return rec;
}

}  // namespace

runtime::DisplayTables make_display_tables() {
  runtime::DisplayTables t{};
  for (int i = 0; i <= 4096; ++i)
    t.srgb[i] = uint16_t(spectral::srgb_encode(i / 4096.0) * 65535.0 + 0.5);
  int32_t at_bayer[16][2];  // a pixel (x, y) of each Bayer value
  for (int32_t y = 0; y < 4; ++y)
    for (int32_t x = 0; x < 4; ++x) {
      at_bayer[platform::kBayer4[y][x]][0] = x;
      at_bayer[platform::kBayer4[y][x]][1] = y;
    }
  for (int i = 0; i <= 4096; ++i) {
    for (const uint32_t bits : {5u, 6u}) {
      const uint32_t q = uint32_t(t.srgb[i]) * ((1u << bits) - 1) / 65535;
      uint32_t k = 0;
      for (const auto& [x, y] : at_bayer)
        k += platform::quantize_channel(t.srgb[i], bits, x, y) > q;
      (bits == 5 ? t.quant5 : t.quant6)[i] = uint16_t(q << 5 | k);
    }
  }
  return t;
}

std::vector<uint8_t> build_pack(const scene::Scene& s, const PackOptions& options) {
  if (s.camera.type == scene::CameraType::kScreen)
    throw scene::SceneError(s.path + ": an asset pack needs a perspective camera");
  if (s.lights.empty() || s.lights.size() > runtime::kMaxPackLights)
    throw scene::SceneError(s.path + ": an asset pack holds 1 to 8 lights");
  for (size_t l = 0; l < s.lights.size(); ++l) {
    const spectral::LightType t = s.lights[l].type;
    if (t == spectral::LightType::kSpot || t == spectral::LightType::kDome)
      throw scene::SceneError(s.path + ": /lights/" + std::to_string(l) + ": a " +
                              (t == spectral::LightType::kSpot ? "spot" : "hemisphere or ambient") +
                              " light: the asset pack (layout version " +
                              std::to_string(runtime::kPackVersion) +
                              ") holds directional and point lights only");
  }
  scene::RenderOptions o;
  o.mode = spectral::ModeSpec{spectral::Mode::kBaked, 0};
  o.numeric = scene::Numeric::kFixedMcu;
  o.threads = 1;
  scene::Renderer r(s, o);  // its frame plan bakes every (material, light) pair
  const fx::FixedPlan& plan = *r.fixed_plan();
  // The runtime shades with the pack's coefficients as they are (no range shift to undo).
  if (plan.range_shift() > 0)
    throw scene::SceneError(s.path +
                            ": a light's baked colour passes 128 in display RGB, the firmware's "
                            "Q8.24 range: lower its irradiance (the runtime's dimmer raises it)");
  PackWriter w;
  runtime::PackHeader h{};
  std::vector<runtime::MeshRecord> meshes;
  for (const scene::Object& obj : s.objects) meshes.push_back(pack_mesh(s, obj, w));
  h.mesh_count = uint32_t(meshes.size());
  h.meshes = w.append(meshes);
  h.light_count = plan.lights().count;
  std::vector<fx::PowerTable> powers;
  std::vector<uint8_t> materials;
  for (uint32_t m = 0; m < s.materials.size(); ++m) {
    const fx::BakedMaterial& b = plan.baked(m);
    runtime::MaterialRecord rec{uint32_t(b.model), uint32_t(b.specular), b.has_diffuse ? 1u : 0u,
                                b.shininess_q8, runtime::kNoPower};
    if (b.specular != spectral::BakedSpecular::kNone && b.model != spectral::Model::kLambert) {
      rec.power = uint32_t(powers.size());
      powers.push_back(plan.power(m));
    }
    const auto* p = reinterpret_cast<const uint8_t*>(&rec);
    materials.insert(materials.end(), p, p + sizeof rec);
    for (uint32_t l = 0; l < h.light_count; ++l) {
      runtime::BakedPairRecord pair{};
      std::memcpy(pair.kd, b.pair[l].kd, sizeof pair.kd);
      std::memcpy(pair.ks, b.pair[l].ks, sizeof pair.ks);
      std::memcpy(pair.table, b.pair[l].table, sizeof pair.table);
      const auto* q = reinterpret_cast<const uint8_t*>(&pair);
      materials.insert(materials.end(), q, q + sizeof pair);
    }
  }
  if (powers.empty()) powers.emplace_back();  // Lambert scenes: one table the kernel never reads
  h.material_count = uint32_t(s.materials.size());
  h.materials = w.append(materials);
  std::vector<runtime::LightRecord> lights;
  for (const spectral::Light& l : s.lights) {
    runtime::LightRecord rec{uint32_t(l.type), {}};
    if (l.type == spectral::LightType::kPoint) {
      rec.vector[0] = float(l.position.x), rec.vector[1] = float(l.position.y);
      rec.vector[2] = float(l.position.z);
    } else {
      const double n = std::sqrt(l.direction.x * l.direction.x + l.direction.y * l.direction.y +
                                 l.direction.z * l.direction.z);
      rec.vector[0] = float(-l.direction.x / n), rec.vector[1] = float(-l.direction.y / n);
      rec.vector[2] = float(-l.direction.z / n);
    }
    lights.push_back(rec);
  }
  h.lights = w.append(lights);
  h.power_count = uint32_t(powers.size());
  h.powers = w.append(powers);
  const runtime::DisplayTables display = make_display_tables();
  h.display = w.append(&display, sizeof display);
  const glm::vec3* v3[3] = {&s.camera.eye, &s.camera.target, &s.camera.up};
  float* out3[3] = {h.eye, h.target, h.up};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out3[i][k] = (*v3[i])[k];
  h.fov_y_deg = s.camera.fov_y_deg;
  h.z_near = s.camera.near_plane;
  h.z_far = s.camera.far_plane;
  h.width = uint32_t(s.image.width);
  h.height = uint32_t(s.image.height);
  h.animation_frames = s.animation.frames;
  h.orbit_turns = float(s.animation.orbit_turns);
  h.spectra = options.spectra ? append_spectra(s, r, w) : 0;
  std::vector<uint8_t>& bytes = w.bytes();
  while (bytes.size() % 4) bytes.push_back(0);
  h.magic = runtime::kPackMagic;
  h.version = runtime::kPackVersion;
  h.total_bytes = uint32_t(bytes.size());
  h.checksum = runtime::fnv1a32(runtime::kFnv32Offset, bytes.data() + sizeof h,
                                uint32_t(bytes.size() - sizeof h));
  std::memcpy(bytes.data(), &h, sizeof h);
  return bytes;
}

std::string pack_as_cpp(const std::vector<uint8_t>& pack, const std::string& name,
                        const std::string& source) {
  std::string out = "// Generated by tools/pack_assets from " + source + ". Do not edit.\n" +
                    "#include <cstdint>\n\nalignas(8) extern const uint8_t " + name + "[] = {";
  char buf[8];
  for (size_t i = 0; i < pack.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%u", i == 0 ? "\n" : (i % 24 ? "," : ",\n"),
                  unsigned(pack[i]));
    out += buf;
  }
  out += "};\nextern const uint32_t " + name + "_bytes = " + std::to_string(pack.size()) + ";\n";
  return out;
}

}  // namespace spectrast::tools
