find_package(benchmark REQUIRED)
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE spectrast_raster spectrast_geometry spectrast_platform
                      benchmark::benchmark spectrast_warnings)

add_executable(bench_shading bench_shading.cpp)
target_link_libraries(bench_shading PRIVATE spectrast_spectral spectrast_platform
                      benchmark::benchmark spectrast_warnings)

# spectrast against Mesa's llvmpipe (OSMesa) on the same frames: scripts/bench.sh runs it.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_executable(vs_llvmpipe vs_llvmpipe.cpp peer_scene.cpp llvmpipe_peer.cpp)
target_link_libraries(vs_llvmpipe PRIVATE spectrast_cli ${OSMESA_LIBRARY} spectrast_warnings)

# Frame time against triangles, pixels, bands and threads, with stage times and slopes.
add_executable(scaling scaling.cpp peer_scene.cpp llvmpipe_peer.cpp)
target_link_libraries(scaling PRIVATE spectrast_cli ${OSMESA_LIBRARY} spectrast_warnings)
