// Bakes a scene into firmware C++: the host renderer (baked mode, fixed point) prepares every
// table, and this writes them out with a shade_at() that names only the kernels the scene uses and
// the interpolation of its fixed-point tier.
//   bake_firmware_scene SCENE.json OUT.cpp WIDTH HEIGHT [fixed | fixed-mcu]
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "apps/cli_common.h"
#include "platform/atomic_file.h"
#include "platform/pixel_layout.h"
#include "raster/cluster_cull.h"
#include "raster/rasterizer.h"
#include "scene/renderer.h"
#include "spectral/variant.h"
#include "tools/asset_packer.h"

namespace {

using namespace spectrast;
namespace fx = spectral::fixed;

void vec(FILE* f, const fx::Vec3& v) {
  std::fprintf(f, "{%lld, %lld, %lld}", (long long)v.x, (long long)v.y, (long long)v.z);
}

void triple(FILE* f, const int32_t v[3]) {
  std::fprintf(f, "{%d, %d, %d}", v[0], v[1], v[2]);
}

// Triangles per cluster of the back-face test (raster/cluster_cull.h). On the M7 budget frame
// (a UV sphere's triangles in ring order, so a cluster is a strip of a band): 8 -> 21.69 M
// instructions, 16 -> 21.43 M, 32 -> 21.52 M, 64 -> 22.60 M (too wide a strip for its cone).
constexpr uint32_t kClusterTriangles = 16;

// The clip-from-world matrix, row-major (as float, the matrix kClip came from), and every
// cluster's bounds.
void write_clusters(FILE* f, const scene::Renderer& r) {
  const glm::mat4 m = r.clip_from_world();  // column-major: m[column][row]
  std::fprintf(f, "const float kClipFromWorld[4][4] = {\n");
  for (int row = 0; row < 4; ++row)
    std::fprintf(f, "    {%a, %a, %a, %a},\n", m[0][row], m[1][row], m[2][row], m[3][row]);
  const auto& positions = r.positions();
  std::vector<float> xyz(3 * positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = positions[i][k];
  const auto* p = reinterpret_cast<const float(*)[3]>(xyz.data());
  const uint32_t triangles = uint32_t(r.indices().size() / 3);
  std::fprintf(f, "};\nconst uint32_t kClusterTriangles = %u;\n", kClusterTriangles);
  std::fprintf(f, "const raster::ClusterBounds kClusters[] = {\n");
  for (uint32_t first = 0; first < triangles; first += kClusterTriangles) {
    const uint32_t n =
        triangles - first < kClusterTriangles ? triangles - first : kClusterTriangles;
    const raster::ClusterBounds b = raster::cluster_bounds(p, r.indices().data(), first, n);
    std::fprintf(f, "    {{%a, %a, %a}, %a, {%a, %a, %a}, %a, %a, %a, %a},\n", b.center[0],
                 b.center[1], b.center[2], b.radius, b.axis[0], b.axis[1], b.axis[2], b.cone_cos,
                 b.cone_sin, b.min_normal, b.min_fatness);
  }
  // Left open, as every table here: the next one's writer closes it.
}

// How shade_at() gets its kernel's input `in` from the weights w and the triangle's vertices v, in
// the tier's interpolation; and the type of the attribute tables that code reads.
struct TierCode {
  const char* attribute_type;
  const char* shading_input;
  const char* inline_all;  // an attribute for shade_at, so its kernels compile into it
};
TierCode tier_code(scene::Numeric numeric) {
  if (numeric == scene::Numeric::kFixedMcu) {
    return {"fx::Vec3i",
            "  const fx::McuInput in = fx::mcu_input(\n"
            "      fx::interpolate_mcu(w, a.position, b.position, c.position),\n"
            "      fx::interpolate_mcu(w, a.normal, b.normal, c.normal), kEye);\n",
            "[[gnu::flatten]] "};
  }

  return {"fx::Vec3",
          "  const fx::ShadingInput in{fx::interpolate(w, a.position, b.position, c.position),\n"
          "                            fx::interpolate(w, a.normal, b.normal, c.normal), kEye};\n",
          ""};
}

// ", " between items, a new line every `per_line`.
const char* separator(size_t i, size_t per_line) {
  return i == 0 ? "\n    " : (i % per_line ? ", " : ",\n    ");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: %s SCENE.json OUT.cpp WIDTH HEIGHT [fixed | fixed-mcu]\n",
                 argv[0]);
    return 2;
  }
  try {
    const auto lib = apps::load_library();
    auto scene = apps::load_scene(argv[1], *lib);
    scene::RenderOptions o;
    o.mode = spectral::ModeSpec{spectral::Mode::kBaked, 0};
    o.numeric = argc == 6 ? apps::parse_numeric(argv[5]) : scene::Numeric::kFixed;
    if (!scene::is_fixed(o.numeric)) throw scene::SceneError("firmware is fixed point");
    // The microcontroller tier takes the cos^n tables and its own interpolation.
    const bool mcu = o.numeric == scene::Numeric::kFixedMcu;
    o.width = std::atoi(argv[3]);
    o.height = std::atoi(argv[4]);
    o.threads = 1;
    if (scene->camera.type == scene::CameraType::kScreen)
      throw scene::SceneError("firmware bakes perspective scenes");
    scene::Renderer r(*scene, o);
    scene::Frame frame;
    r.render(frame);  // fills the clip-space vertices
    const fx::FixedPlan& plan = *r.fixed_plan();
    if (plan.range_shift() > 0)  // the baked image shades the coefficients as they are
      throw scene::SceneError("a light's baked colour passes 128 in display RGB (Q8.24)");
    // Capacities measured on this very frame (plus an eighth), so the image's RAM is what the
    // scene needs, not a worst case.
    const raster::FrameStats& st = r.stats();
    raster::RasterConfig c = r.raster_config();
    c.max_vertices_per_submit = uint32_t(r.clip_vertices().size());
    c.max_triangles = st.setups + st.setups / 8 + 16;
    c.max_clipped = st.clipped + st.clipped / 8 + 4;
    c.bin_chunks = st.bin_chunks_used + st.bin_chunks_used / 8 + 16;
    const size_t arena = raster::Rasterizer::arena_bytes(c);
    const std::string error =
        platform::write_atomically(argv[2], [&](const std::string& temp) -> std::string {
          FILE* f = std::fopen(temp.c_str(), "w");
          if (!f) return "cannot open for writing";
          std::fprintf(f, "// Generated by tools/bake_firmware_scene.cpp from %s. Do not edit.\n",
                       argv[1]);
          std::fprintf(f,
                       "#include \"boards/firmware/firmware_scene.h\"\n#include "
                       "\"boards/firmware/pixel_pack.h\"\n%s\nnamespace "
                       "spectrast::firmware {\n\n",
                       mcu ? "#include \"spectral/fixed/interpolate.h\"\n"
                             "#include \"spectral/fixed/mcu_kernels.h\"\n"
                           : "#include \"spectral/fixed/interpolate.h\"\n");
          std::fprintf(f,
                       "using spectral::BakedSpecular;\nusing spectral::LightType;\nusing "
                       "spectral::Model;\n\n");
          std::fprintf(f, "const SceneInfo kScene = {%d, %d, %d, %zu, %zu, %u, %u, %u, %u};\n\n",
                       c.width, c.height, c.samples, r.clip_vertices().size(),
                       r.indices().size() / 3, uint32_t(scene->materials.size()), c.max_triangles,
                       c.max_clipped, c.bin_chunks);
          // Room for another ABI's padding (a 32-bit target lays the same structs out no larger).
          std::fprintf(f, "alignas(8) uint8_t g_arena[%zu];\nconst uint32_t kArenaBytes = %zu;\n\n",
                       arena + 4096, arena + 4096);
          std::fprintf(f, "const raster::ClipVertex kClip[] = {\n");
          for (const auto& v : r.clip_vertices())
            std::fprintf(f, "    {%a, %a, %a, %a},\n", v.x, v.y, v.z, v.w);
          std::fprintf(f, "};\nconst uint32_t kIndices[] = {");
          for (size_t i = 0; i < r.indices().size(); ++i)
            std::fprintf(f, "%s%u", separator(i, 12), r.indices()[i]);
          std::fprintf(f, "};\n");
          write_clusters(f, r);
          // One material: shade_at calls its kernel without a table lookup and a switch.
          const bool one_material = scene->materials.size() == 1;
          if (!one_material) {
            std::fprintf(f, "};\nconst uint16_t kMaterialOf[] = {");
            for (size_t i = 0; i < r.material_of().size(); ++i)
              std::fprintf(f, "%s%u", separator(i, 24), r.material_of()[i]);
          }
          const TierCode code = tier_code(o.numeric);
          // A vertex's attributes side by side: one address per vertex in shade_at.
          std::fprintf(
              f,
              "};\nstruct Vertex {\n  %s position;  // Q16.16\n  %s normal;    // Q2.30\n};\n"
              "const Vertex kVertices[] = {\n",
              code.attribute_type, code.attribute_type);
          for (size_t i = 0; i < r.positions_q16().size(); ++i) {
            std::fprintf(f, "    {");
            vec(f, r.positions_q16()[i]);
            std::fprintf(f, ", ");
            vec(f, r.normals_q30()[i]);
            std::fprintf(f, "},\n");
          }
          std::fprintf(f, "};\nconst fx::Vec3 kEye = ");
          vec(f, scene::fixed_position(r.eye()));
          // The display packer's tables, as the asset packs hold them (tools/asset_packer.h).
          const runtime::DisplayTables display = tools::make_display_tables();
          const std::pair<const char*, const uint16_t*> tables[3] = {
              {"kSrgbLut", display.srgb}, {"kQuant5", display.quant5}, {"kQuant6", display.quant6}};
          for (const auto& [name, values] : tables) {
            std::fprintf(f, "%s\nconst uint16_t %s[4097] = {",
                         name == tables[0].first ? ";\n" : "};", name);
            for (int i = 0; i <= 4096; ++i)
              std::fprintf(f, "%s%u", separator(size_t(i), 16), unsigned(values[i]));
          }
          std::fprintf(f, "};\n\nnamespace {\n\nconst fx::Lights kLights = {%u, {\n",
                       plan.lights().count);
          bool all_directional = true;  // then the mcu kernels skip the per-light type tests
          bool domes = false;           // then they take the kernels with the dome test
          for (uint32_t l = 0; l < plan.lights().count; ++l) {
            const fx::Light& L = plan.lights().light[l];
            all_directional = all_directional && L.type == spectral::LightType::kDirectional;
            domes = domes || L.type == spectral::LightType::kDome;
            const char* type = L.type == spectral::LightType::kPoint  ? "kPoint"
                               : L.type == spectral::LightType::kSpot ? "kSpot"
                               : L.type == spectral::LightType::kDome ? "kDome"
                                                                      : "kDirectional";
            std::fprintf(f, "    {LightType::%s, ", type);
            vec(f, L.to_light);
            std::fprintf(f, ", ");
            vec(f, L.position);
            std::fprintf(f, ", %d, %d},\n", int(L.spot_scale), int(L.spot_offset));
          }
          std::fprintf(f, "}};\n\n");
          if (mcu) std::fprintf(f, "const fx::PowerTable kNoPower{};\n\n");
          std::set<std::string> kernels;
          std::string cases;
          for (uint32_t m = 0; m < scene->materials.size(); ++m) {
            const fx::BakedMaterial& b = plan.baked(m);
            const spectral::BakedVariant kernel =
                spectral::canonical(spectral::BakedVariant{b.model, b.specular, b.has_diffuse});
            std::fprintf(
                f,
                "const fx::BakedMaterial kMaterial%u = {Model::%s, BakedSpecular::%s, %s, %uu, "
                "{%d, %d}, {\n",
                m, spectral::enumerator_name(b.model), spectral::enumerator_name(b.specular),
                b.has_diffuse ? "true" : "false", b.shininess_q8, b.dome.ramp_q20,
                b.dome.solid_q30);
            for (uint32_t l = 0; l < plan.lights().count; ++l) {
              std::fprintf(f, "    {");
              triple(f, b.pair[l].kd);
              std::fprintf(f, ", ");
              triple(f, b.pair[l].ks);
              std::fprintf(f, ", {");
              if (b.specular == spectral::BakedSpecular::kTable) {
                for (int j = 0; j < spectral::kBakedTableSize; ++j)
                  triple(f, b.pair[l].table[j]), std::fprintf(f, ", ");
              }
              std::fprintf(f, "}},\n");
            }
            std::fprintf(f, "}};\n");
            const std::string ms = std::to_string(m);
            std::string tables = "kMaterial" + ms;
            if (mcu && b.specular != spectral::BakedSpecular::kNone) {
              const fx::PowerTable& t = plan.power(m);
              std::fprintf(f, "const fx::PowerTable kPower%u = {%d, %uu, %d, {", m, t.lo, t.scale,
                           t.shift);
              for (int i = 0; i <= fx::kPowerIntervals; ++i)
                std::fprintf(f, "%s%d", separator(size_t(i), 8), t.value[i]);
              std::fprintf(f, "}};\n");
              tables += ", kPower" + ms;
            } else if (mcu) {
              tables += ", kNoPower";  // Lambert: the kernel never reads it
            }
            const std::string k =
                std::string(mcu ? "fx::shade_baked_mcu<Model::" : "fx::shade_baked<Model::") +
                spectral::enumerator_name(kernel.model) +
                ", BakedSpecular::" + spectral::enumerator_name(kernel.specular) + ", " +
                (kernel.diffuse ? "true" : "false") +
                (mcu && domes             ? ", fx::LightSet::kWithDomes"
                 : mcu && all_directional ? ", fx::LightSet::kDirectional"
                                          : "") +
                ">";
            kernels.insert(k);
            const std::string call = k + "(in, " + tables + ", kLights);\n";
            cases += one_material ? "  *out = " + call
                                  : "    case " + ms + ": *out = " + call + "      return;\n";
          }
          std::fprintf(
              f, "\n}  // namespace\n\n// The kernels this scene uses (%zu):", kernels.size());
          for (const auto& k : kernels) std::fprintf(f, "\n//   %s", k.c_str());
          std::fprintf(
              f,
              "\n%svoid shade_at(uint32_t prim, float b0, float b1, float b2, fx::Rgb24* out) {\n"
              "  const float bary[3] = {b0, b1, b2};\n"
              "  int32_t w[3];\n"
              "  fx::bary_q30_inside(bary, w);\n"
              "  const uint32_t* v = &kIndices[3 * prim];\n"
              "  const Vertex &a = kVertices[v[0]], &b = kVertices[v[1]], &c = kVertices[v[2]];\n%s"
              "%s%s%s}\n\n"
              "[[gnu::flatten]] void shade_rgb565(uint32_t prim, float b0, float b1, float b2,\n"
              "                                   uint32_t round_up, uint8_t* out) {\n"
              "  fx::Rgb24 c;\n"
              "  shade_at(prim, b0, b1, b2, &c);\n"
              "  store_rgb565(pack_rgb565(c, round_up), out);\n"
              "}\n\n"
              "}  // namespace spectrast::firmware\n",
              code.inline_all, code.shading_input,
              one_material ? "" : "  switch (kMaterialOf[prim]) {\n", cases.c_str(),
              one_material ? "" : "    default: *out = {0, 0, 0};\n  }\n");
          return std::fclose(f) == 0 ? "" : "cannot close";
        });
    if (!error.empty()) throw scene::SceneError(error);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bake_firmware_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
