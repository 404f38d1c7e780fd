# runtime/: the firmware component (renderer.h). Freestanding like raster/ and spectral/: no heap,
# exceptions, RTTI or OS calls; firmware links it with an asset pack (tools/pack_assets.cpp).
#
# Its tile size may differ from the rest of the build's: a strip is a row of tiles, and its RAM
# (two strip buffers and a depth buffer a tile) grows with the tile, so the Cortex-M presets
# build the component with 32-pixel tiles and the baked still frames with 64. A consumer links
# either, never both (the tile size is a compile definition of the raster target).
set(SPECTRAST_RUNTIME_TILE_SIZE ${SPECTRAST_TILE_SIZE} CACHE STRING
    "Tile edge of the firmware component's rasterizer (16, 32 or 64)")
set(runtime_raster spectrast_raster)
if(NOT SPECTRAST_RUNTIME_TILE_SIZE EQUAL SPECTRAST_TILE_SIZE)
  spectrast_add_raster(spectrast_raster_runtime ${SPECTRAST_RUNTIME_TILE_SIZE})
  set(runtime_raster spectrast_raster_runtime)
endif()
# component_sources.txt lists every source a firmware build compiles (docs/embedding.md,
# examples/embed/build.sh): runtime/'s are this library's, and raster/'s must be the raster
# library's, checked here so the list cannot drift.
file(STRINGS component_sources.txt component_sources)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS component_sources.txt)
set(runtime_sources "")
set(raster_sources "")
foreach(f ${component_sources})
  if(f MATCHES "^runtime/")
    list(APPEND runtime_sources ${PROJECT_SOURCE_DIR}/${f})
  else()
    list(APPEND raster_sources ${PROJECT_SOURCE_DIR}/${f})
  endif()
endforeach()
get_target_property(raster_target_sources ${runtime_raster} SOURCES)
if(NOT raster_sources STREQUAL raster_target_sources)
  message(FATAL_ERROR "runtime/component_sources.txt lists raster sources ${raster_sources}, "
                      "but ${runtime_raster} builds ${raster_target_sources}")
endif()
add_library(spectrast_runtime STATIC ${runtime_sources})
target_include_directories(spectrast_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spectrast>)
target_link_libraries(spectrast_runtime PUBLIC ${runtime_raster}
                      PRIVATE $<BUILD_INTERFACE:spectrast_warnings>
                      $<BUILD_INTERFACE:spectrast_freestanding>)
add_library(spectrast::runtime ALIAS spectrast_runtime)
if(SPECTRAST_BARE_METAL)
  target_compile_options(spectrast_runtime PRIVATE -ffunction-sections -fdata-sections)
endif()
spectrast_bare_metal_tuning(spectrast_runtime frame)  # cmake/bare_metal_tuning.cmake
