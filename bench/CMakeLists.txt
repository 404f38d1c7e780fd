find_package(benchmark REQUIRED)
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE spectrast_raster spectrast_geometry spectrast_platform
                      benchmark::benchmark spectrast_warnings)

add_executable(bench_shading bench_shading.cpp)
target_link_libraries(bench_shading PRIVATE spectrast_spectral spectrast_platform
                      benchmark::benchmark spectrast_warnings)

# spectrast against Mesa's llvmpipe (OSMesa) on the same frames, and how frame time scales:
# scripts/bench.sh runs both.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(spectrast_bench_frames STATIC peer_scene.cpp llvmpipe_peer.cpp)
target_include_directories(spectrast_bench_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_bench_frames PUBLIC spectrast_cli ${OSMESA_LIBRARY}
                      PRIVATE spectrast_warnings)
target_compile_definitions(spectrast_bench_frames PRIVATE SPECTRAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(vs_llvmpipe vs_llvmpipe.cpp)
target_link_libraries(vs_llvmpipe PRIVATE spectrast_bench_frames spectrast_warnings)
add_executable(llvmpipe_frames llvmpipe_frames.cpp)
target_link_libraries(llvmpipe_frames PRIVATE spectrast_bench_frames spectrast_warnings)
add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE spectrast_bench_frames spectrast_warnings)

if(SPECTRAST_BUILD_TESTS)
  # Equal work: the peer's image equals spectrast's baked frame (no timing is asserted). In the
  # linear target both are encoded by the same rule afterwards; in the sRGB8 target GL encodes
  # by its own rule, which moves a code here and there (measured: mean 0.03 on the quick set).
  add_test(NAME bench_llvmpipe_draws_the_same_image
           COMMAND vs_llvmpipe --threads one --set quick --rounds 1 --target half
                   --check-equal-image 0.01)
  add_test(NAME bench_llvmpipe_draws_the_same_srgb8_image
           COMMAND vs_llvmpipe --threads one --set quick --rounds 1 --target srgb8
                   --check-equal-image 0.05)
  set_tests_properties(bench_llvmpipe_draws_the_same_image bench_llvmpipe_draws_the_same_srgb8_image
                       PROPERTIES LABELS "bench" TIMEOUT 300)
endif()
