// What one frame knows of one instance, prepared before its first pass (frame_prepare.cpp):
// everything shading needs in the instance's object space, where the packed vertices are.
//
// Shading in object space needs no per-vertex world attributes in RAM: for a model matrix
// A = s R (rotation R, uniform scale s > 0) and translation t, world dot products are object ones
// for directions (R^T keeps angles), positions map by A^-1 (p - t) = R^T (p - t) / s, and a point
// light's 1 / r^2 in object units is s^2 times the world one, which the dimmer takes back.
#pragma once

#include <cstdint>

#include "raster/cluster_cull.h"
#include "runtime/asset_pack.h"
#include "runtime/fixed_vertex.h"
#include "runtime/float_vertex.h"
#include "runtime/renderer.h"
#include "spectral/fixed/mcu_kernels.h"

namespace spectrast::runtime {

namespace fx = spectral::fixed;

// A packed material as one instance shades it: the record's fields, and one pair per light of
// the pack (the packed coefficients times the light's dimmer) in the renderer's memory, where
// fx::BakedMaterial would hold kMaxLights of them (12.5 KB) whatever the pack's light count.
struct DimmedMaterial {
  spectral::Model model;
  spectral::BakedSpecular specular;
  bool has_diffuse;
  uint32_t shininess_q8;
  fx::BakedPair* pair;
};

// A covered pixel's colour: the triangle's three packed vertices (asset_format.h's PackedVertex:
// grid positions, 16-bit normals) interpolated at its Q2.30 weights (packed_interpolate.h) and
// shaded by the instance's material, one call a pixel.
using Kernel = fx::Rgb24 (*)(const Renderer::InstanceState& s, const PackedVertex* const corner[3],
                             const int32_t weights[3]);

struct Renderer::InstanceState {
  MeshView mesh;
  float clip_from_object[4][4];
  FixedWindowTransform fixed_window;  // VertexStage::kFixed's window from grid
  FloatWindowTransform float_window;  // VertexStage::kFloat's
  fx::Lights lights;                  // object space: unit Q2.30 directions, Q16.16 positions
  fx::Vec3 eye;                       // object space, Q16.16
  Kernel kernel;
  Kernel lobe_free_kernel;  // the same without the lobe (select_lobe_free_kernel)
  const fx::PowerTable* power;
  DimmedMaterial material;
};

// A prim number: instance (8 bits), meshlet of its mesh (17 bits), triangle of the meshlet (7).
inline uint32_t prim_base(uint32_t instance, uint32_t meshlet) {
  return instance << 24 | meshlet << 7;
}

// The microcontroller kernel for a packed material (shade_baked_mcu's variants, chosen once).
Kernel select_kernel(const MaterialRecord& m, bool all_directional);
// The same material's kernel where its lobe is 0 (lobe_bound.h): its diffuse term alone, as
// Lambert, the same bits as select_kernel's there; null without a diffuse term, where every such
// pixel is black (strip_draw.h's draw_black_to_canvas).
Kernel select_lobe_free_kernel(const MaterialRecord& m, bool all_directional);

}  // namespace spectrast::runtime
