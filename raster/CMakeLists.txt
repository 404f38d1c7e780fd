# raster/: the fixed-point tile rasterizer. Freestanding: no heap, exceptions, RTTI or OS calls.
function(spectrast_add_raster name tile_size)
  # Sources are named from this folder so the function works when called from tests/ too.
  set(dir ${PROJECT_SOURCE_DIR}/raster)
  add_library(${name} STATIC ${dir}/clip.cpp ${dir}/cluster_cull.cpp ${dir}/rasterizer.cpp
              ${dir}/rasterizer_memory.cpp ${dir}/setup.cpp)
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spectrast>)
  # Part of the target, installed too: a consumer compiles the headers with the library's size.
  target_compile_definitions(${name} PUBLIC SPECTRAST_TILE_SIZE=${tile_size})
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:spectrast_warnings>
                        $<BUILD_INTERFACE:spectrast_freestanding>)
  spectrast_bare_metal_tuning(${name} raster)  # cmake/bare_metal_tuning.cmake
endfunction()

spectrast_add_raster(spectrast_raster ${SPECTRAST_TILE_SIZE})
add_library(spectrast::raster ALIAS spectrast_raster)

# The same sources compiled as a freestanding C++ implementation would: the build fails if
# raster/ reaches for a hosted header, and the symbol check (tests/) fails if it calls the OS,
# the heap or the exception runtime.
add_library(spectrast_raster_freestanding_check STATIC clip.cpp cluster_cull.cpp rasterizer.cpp
            rasterizer_memory.cpp setup.cpp)
target_include_directories(spectrast_raster_freestanding_check PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(spectrast_raster_freestanding_check PRIVATE
                           SPECTRAST_TILE_SIZE=${SPECTRAST_TILE_SIZE})
target_compile_options(spectrast_raster_freestanding_check PRIVATE -ffreestanding
                       -fno-asynchronous-unwind-tables)
target_link_libraries(spectrast_raster_freestanding_check PRIVATE spectrast_warnings
                      spectrast_freestanding)
