// An OBJ file's MTL materials as the seed's models, by these rules (the Wavefront MTL
// illumination model 2's terms):
//   - Phong, its exponent n = Ns clamped to [1, 10^6] (an Ns of 0, "no highlight", gives 1);
//   - k_d = Kd, linear sRGB, uplifted as a reflectance (rgb_uplift_fit.h), each channel clamped
//     to [0, 1];
//   - k_s = Ks the same way, a constant (no Fresnel: MTL has none); none where Ks is black.
//   - a map_Kd texture (PNG or JPEG, beside the OBJ file) is k_d, times Kd (kd_texture.h).
// MTL's texture options (-clamp, -o, -s ...) are not read: the texture repeats.
#pragma once

#include <string>
#include <vector>

#include "scene/mesh_loader.h"
#include "scene/scene.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

// `q` is the entry's JSON path in r's file, for errors; a map_Kd texture is read beside
// `obj_file` and kept in `scene`.
spectral::Material material_from_mtl(const ObjMaterial& m, const SpectrumParser& spectra,
                                     const JsonReader& r, const std::string& q,
                                     const std::string& obj_file, Scene& scene);

// The objects of an OBJ entry without a "material" (j at JSON pointer p, its mesh {"obj":
// FILE}): one per usemtl material of the file, each with the material of the rules above (one
// scene material per MTL name, named FILE#NAME). Faces without a usemtl are an error there.
std::vector<Object> obj_objects(const JsonReader& r, const Json& j, const std::string& p,
                                const SpectrumParser& spectra, Scene& scene);

}  // namespace spectrast::scene
