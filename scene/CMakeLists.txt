# scene/: the JSON scene format (nlohmann-json), meshes (tinyobjloader, tinygltf) and the host
# renderer.
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)

# The JSON reader is shared with the board profiles, which cross builds have too.
add_library(spectrast_json STATIC json_reader.cpp)
target_include_directories(spectrast_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_json PUBLIC nlohmann_json::nlohmann_json glm::glm
                      PRIVATE spectrast_warnings)
if(NOT SPECTRAST_HOST_TOOLS)
  return()
endif()

# The uplift's fit: the build-time optimiser (tools/gen_rgb_uplift.cpp) links it, so it cannot
# depend on the tables it makes.
add_library(spectrast_uplift_fit STATIC rgb_uplift_fit.cpp)
target_include_directories(spectrast_uplift_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_uplift_fit PUBLIC spectrast_spectral PRIVATE spectrast_warnings)

find_package(tinyobjloader REQUIRED)
add_library(spectrast_scene STATIC mesh_loader.cpp obj_loader.cpp gltf_loader.cpp gltf_accessors.cpp gltf_textures.cpp kd_texture.cpp texture_parser.cpp tiny_gltf_impl.cpp scene_parser.cpp light_parser.cpp obj_materials.cpp
            spectrum_parser.cpp rgb_spectrum_parser.cpp gltf_materials.cpp gltf_objects.cpp renderer.cpp srgb8_frame.cpp parallel_setup.cpp
           )
target_include_directories(spectrast_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_scene PUBLIC spectrast_json spectrast_raster spectrast_platform spectrast_geometry spectrast_spectral
                      nlohmann_json::nlohmann_json spectrast_uplift_fit spectrast_uplift_tables
                      PRIVATE tinyobjloader::tinyobjloader
                      spectrast_warnings)
# tinygltf's own code is not held to our warnings.
set_source_files_properties(tiny_gltf_impl.cpp PROPERTIES COMPILE_OPTIONS -w)
