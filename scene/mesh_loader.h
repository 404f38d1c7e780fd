// Meshes in a scene file: generated shapes, inline triangles, and Wavefront OBJ files
// (tinyobjloader).
#pragma once

#include "geometry/mesh.h"
#include "scene/json_reader.h"
#include "scene/spectrum_parser.h"

namespace spectrast::scene {

geometry::Mesh load_mesh(const JsonReader& r, const Json& j, const std::string& path,
                         const SpectrumParser& files);

// Reads an OBJ file; normals from the file, else averaged from the faces. Throws SceneError.
geometry::Mesh load_obj(const std::string& file, const std::string& json_path, const JsonReader& r);
// The same from the file's text (`file` names it in messages).
geometry::Mesh load_obj_text(const std::string& text, const std::string& file,
                             const std::string& json_path, const JsonReader& r);

}  // namespace spectrast::scene
