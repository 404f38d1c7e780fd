# The firmware scene: bakes SPECTRAST_FIRMWARE_SCENE into integer tables at build time (host
# builds; cross and bare-metal builds compile the host's baked source) with render_frame(), which
# every image links: the host's, the Linux boards', the MPS2 images.
set(SPECTRAST_FIRMWARE_SCENE ${PROJECT_SOURCE_DIR}/scenes/tcs-metals-d65.json CACHE FILEPATH
    "Scene baked into the firmware images")
set(SPECTRAST_FIRMWARE_SIZE 160 120 CACHE STRING "Firmware frame width and height")
set(firmware_scene_cpp ${SPECTRAST_GENERATED}/firmware_scene.cpp)
if(SPECTRAST_HOST_TOOLS)
  add_custom_command(
    OUTPUT ${firmware_scene_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPECTRAST_GENERATED}
    COMMAND bake_firmware_scene ${SPECTRAST_FIRMWARE_SCENE} ${firmware_scene_cpp} ${SPECTRAST_FIRMWARE_SIZE}
    DEPENDS bake_firmware_scene ${SPECTRAST_FIRMWARE_SCENE}
    COMMENT "Baking ${SPECTRAST_FIRMWARE_SCENE} into firmware"
    VERBATIM)
endif()
add_library(spectrast_firmware_scene STATIC ${firmware_scene_cpp} render_frame.cpp)
target_include_directories(spectrast_firmware_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_firmware_scene PUBLIC spectrast_raster PRIVATE spectrast_freestanding)
