// glTF 2.0 files (.gltf, .glb; Debian's tinygltf): every triangle primitive the file's scene
// draws, placed by its node hierarchy in the file's world space (glTF's metres, +y up,
// counter-clockwise fronts: the scene format's own conventions), by material and merged into one
// indexed mesh; the materials' metallic-roughness parameters; the perspective camera and
// KHR_lights_punctual light nodes. An object's mesh takes the merged mesh (mesh_loader.h), an
// object taking the file whole the rest too (gltf_objects.h).
//
// What is checked, with the file and the glTF JSON path in the message: every accessor, buffer
// view and buffer index and byte range; component types and element types; indices within the
// primitive's vertices; finite positions and normals; node cycles; extensions the file requires.
// What the file holds and is not drawn (skins, morph targets, animations, unused extensions,
// points and lines) is named in one note line each; cameras and lights a scene does not take,
// by note_untaken.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "scene/json_reader.h"
#include "spectral/texture.h"

namespace spectrast::scene {

// A texture as the file gives it (glTF 2.0 sections 3.8.2 to 3.8.4): its image's encoded bytes
// (PNG or JPEG, decoded by the material's rules) and its sampler.
struct GltfTexture {
  int texcoord = 0;   // the primitives' TEXCOORD_n
  std::string image;  // the image's glTF path ("images[N]"), for messages
  std::string bytes;
  spectral::TextureSampler sampler;
};

// A glTF material's metallic-roughness parameters (glTF 2.0 section 3.9), as the file gives them.
struct GltfMaterial {
  std::string name;                     // the file's, or "material N"
  double base_color[4] = {1, 1, 1, 1};  // linear, sRGB primaries, alpha last
  double metallic = 1, roughness = 1;
  bool double_sided = false;
  std::string alpha_mode = "OPAQUE";
  double alpha_cutoff = 0.5;  // MASK: drawn where alpha >= the cutoff
  bool base_color_texture = false;
  GltfTexture base_texture;  // when base_color_texture
  std::string metal;  // extras.spectrast_metal: "Au", "Ag", "Cu" or "Al", when the file names one
};

// The triangles of one glTF material (material -1: primitives without one, glTF's default).
struct GltfPart {
  int material = -1;
  geometry::Mesh mesh;
};

// A perspective camera node, in the file's world space.
struct GltfCamera {
  glm::dvec3 eye, forward, up;               // forward: the node's -z, up: its +y
  double yfov_rad = 0, znear = 0, zfar = 0;  // zfar 0: none given (infinite)
};

// A KHR_lights_punctual light node, in the file's world space.
struct GltfLight {
  std::string name, type;       // "directional", "point" or "spot"
  double color[3] = {1, 1, 1};  // linear, sRGB primaries
  double intensity = 1;         // lux (directional) or candela (point, spot)
  double range = 0;             // 0: none
  // Spot: the cone's half angles in radians, 0 <= inner < outer <= pi/2 (checked).
  double inner_cone_rad = 0, outer_cone_rad = 0.7853981633974483;
  glm::dvec3 position, direction;  // direction: the node's -z, where the light travels
};

struct GltfMesh {
  geometry::Mesh mesh;                  // every part merged
  std::vector<GltfPart> parts;          // by material, in the order first drawn
  std::vector<GltfMaterial> materials;  // the file's, indexed as GltfPart::material
  std::vector<GltfCamera> cameras;      // the scene's camera nodes, in node order
  std::vector<GltfLight> lights;        // the scene's light nodes, in node order
  std::vector<std::string> notes;       // one line each: what the file holds that is not drawn
};

// The notes for the file's cameras and lights that a scene does not take (an object's mesh takes
// neither).
void note_untaken(const GltfMesh& g, const std::string& file, bool camera, bool lights,
                  std::vector<std::string>* notes);

// Reads `file` (binary when it starts with the "glTF" magic); external buffers resolve against
// its folder. Throws SceneError naming json_path (the scene file's place of the mesh).
GltfMesh load_gltf(const std::string& file, const std::string& json_path, const JsonReader& r);

// The same from the file's bytes (`file` names it in messages), with no file system access:
// a buffer stored in another file is an error (the fuzz target's entry).
GltfMesh load_gltf_bytes(const std::string& bytes, const std::string& file,
                         const std::string& json_path, const JsonReader& r);

}  // namespace spectrast::scene
