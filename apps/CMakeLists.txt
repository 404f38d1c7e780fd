add_executable(spectrast-raster-demo raster_demo.cpp)
target_link_libraries(spectrast-raster-demo PRIVATE spectrast_raster spectrast_geometry spectrast_platform
                      spectrast_warnings)
