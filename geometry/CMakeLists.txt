# geometry/: host-side mesh generation and the GLM vertex stage that feeds raster/.
find_package(glm REQUIRED)

add_library(spectrast_geometry STATIC crease_normals.cpp mesh.cpp vertex_stage.cpp)
target_include_directories(spectrast_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(spectrast_geometry PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE)
target_link_libraries(spectrast_geometry PUBLIC glm::glm PRIVATE spectrast_warnings)
