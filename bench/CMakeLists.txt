find_package(benchmark REQUIRED)
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE spectrast_raster spectrast_geometry spectrast_platform
                      benchmark::benchmark spectrast_warnings)

add_executable(bench_shading bench_shading.cpp)
target_link_libraries(bench_shading PRIVATE spectrast_spectral spectrast_platform
                      benchmark::benchmark spectrast_warnings)
