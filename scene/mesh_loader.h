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

// Reads an OBJ file (scene/obj_loader.cpp): one vertex per distinct position and normal of its
// face corners; a corner without a normal (or with one that is not a direction) takes the
// crease-angle rule of geometry/crease_normals.h. Throws SceneError.
geometry::Mesh load_obj(const std::string& file, const std::string& json_path, const JsonReader& r);
// The same from the file's text (`file` names it in messages).
geometry::Mesh load_obj_text(const std::string& text, const std::string& file,
                             const std::string& json_path, const JsonReader& r);

}  // namespace spectrast::scene
