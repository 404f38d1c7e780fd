# runtime/: the firmware component (renderer.h). Freestanding like raster/ and spectral/: no heap,
# exceptions, RTTI or OS calls; firmware links it with an asset pack (tools/pack_assets.cpp).
add_library(spectrast_runtime STATIC asset_pack.cpp frame_input.cpp frame_prepare.cpp
            kernel_select.cpp renderer.cpp)
target_include_directories(spectrast_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_runtime PUBLIC spectrast_raster
                      PRIVATE spectrast_warnings spectrast_freestanding)
if(SPECTRAST_BARE_METAL)
  target_compile_options(spectrast_runtime PRIVATE -ffunction-sections -fdata-sections)
endif()
