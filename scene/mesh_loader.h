// Meshes in a scene file: generated shapes, inline triangles, Wavefront OBJ files
// (tinyobjloader) and glTF 2.0 files (gltf_loader.h).
#pragma once

#include "geometry/mesh.h"
#include "scene/json_reader.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

// `notes` takes what a mesh file holds that is not drawn, one line each.
geometry::Mesh load_mesh(const JsonReader& r, const Json& j, const std::string& path,
                         const SpectrumParser& files, std::vector<std::string>* notes);

// A mesh file's bytes (at most 1 GiB); SceneError naming json_path and the `kind` of file when it
// cannot be read.
std::string read_mesh_file(const std::string& file, const char* kind, const std::string& json_path,
                           const JsonReader& r);

// Reads an OBJ file (scene/obj_loader.cpp): one vertex per distinct position, normal and texture
// coordinate of its face corners; a corner without a normal (or with one that is not a direction)
// takes the crease-angle rule of geometry/crease_normals.h. Throws SceneError.
geometry::Mesh load_obj(const std::string& file, const std::string& json_path, const JsonReader& r);
// The same from the file's text (`file` names it in messages).
geometry::Mesh load_obj_text(const std::string& text, const std::string& file,
                             const std::string& json_path, const JsonReader& r);

// An OBJ file's materials (its mtllib's newmtl entries, as tinyobjloader reads them).
struct ObjMaterial {
  std::string name;
  double kd[3] = {0, 0, 0}, ks[3] = {0, 0, 0};  // Kd, Ks
  double ns = 1;                                // Ns, the specular exponent
  std::string diffuse_texture;                  // map_Kd's file, relative to the OBJ's folder
};
// The triangles of one usemtl material (material -1: faces before any usemtl).
struct ObjPart {
  int material = -1;
  geometry::Mesh mesh;
};
struct ObjFile {
  std::vector<ObjPart> parts;  // in the order each material is first drawn
  std::vector<ObjMaterial> materials;
};
// The file with its MTL materials (mtllib, found beside the file): each part's vertices as
// load_obj makes them. An mtllib that cannot be read is a SceneError naming it.
ObjFile load_obj_parts(const std::string& file, const std::string& json_path, const JsonReader& r);

}  // namespace spectrast::scene
