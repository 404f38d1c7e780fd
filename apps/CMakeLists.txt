find_package(CLI11 REQUIRED)

add_executable(spectrast-raster-demo raster_demo.cpp)
target_link_libraries(spectrast-raster-demo PRIVATE spectrast_raster spectrast_geometry spectrast_platform
                      spectrast_warnings)

add_library(spectrast_cli STATIC cli_common.cpp)
target_include_directories(spectrast_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_cli PUBLIC spectrast_scene PRIVATE spectrast_warnings)

add_executable(spectrast spectrast.cpp)
target_link_libraries(spectrast PRIVATE spectrast_cli spectrast_verify CLI11::CLI11 spectrast_version
                      spectrast_warnings)

add_executable(spectrast-sim spectrast_sim.cpp)
target_link_libraries(spectrast-sim PRIVATE spectrast_cli spectrast_boards spectrast_runtime_display
                      spectrast_packer CLI11::CLI11 spectrast_version spectrast_warnings)
