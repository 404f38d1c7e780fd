# raster/: the fixed-point tile rasterizer. Freestanding: no heap, exceptions, RTTI or OS calls.
function(spectrast_add_raster name tile_size)
  add_library(${name} STATIC clip.cpp rasterizer.cpp setup.cpp)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC SPECTRAST_TILE_SIZE=${tile_size})
  target_link_libraries(${name} PRIVATE spectrast_warnings spectrast_freestanding)
endfunction()

spectrast_add_raster(spectrast_raster ${SPECTRAST_TILE_SIZE})
