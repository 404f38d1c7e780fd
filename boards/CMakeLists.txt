# boards/: board profiles, the firmware frame loop, and (issue 5) toolchains and entry points.
add_library(spectrast_boards STATIC board_profile.cpp firmware_loop.cpp)
target_include_directories(spectrast_boards PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_boards PUBLIC spectrast_scene PRIVATE spectrast_warnings)

# Firmware: a scene baked at build time, rendered with the fixed-point path into an RGB565
# framebuffer. The host build runs in tests; boards cross-compile the same sources.
set(SPECTRAST_FIRMWARE_SCENE ${PROJECT_SOURCE_DIR}/scenes/tcs-metals-d65.json CACHE FILEPATH
    "Scene baked into the firmware images")
set(SPECTRAST_FIRMWARE_SIZE 160 120 CACHE STRING "Firmware frame width and height")
set(firmware_scene_cpp ${CMAKE_BINARY_DIR}/generated/firmware_scene.cpp)
add_custom_command(
  OUTPUT ${firmware_scene_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
  COMMAND bake_firmware_scene ${SPECTRAST_FIRMWARE_SCENE} ${firmware_scene_cpp} ${SPECTRAST_FIRMWARE_SIZE}
  DEPENDS bake_firmware_scene ${SPECTRAST_FIRMWARE_SCENE}
  COMMENT "Baking ${SPECTRAST_FIRMWARE_SCENE} into firmware"
  VERBATIM)
add_library(spectrast_firmware_scene STATIC ${firmware_scene_cpp} firmware/render_frame.cpp)
target_include_directories(spectrast_firmware_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_firmware_scene PUBLIC spectrast_raster PRIVATE spectrast_freestanding)
add_executable(firmware_host firmware/host_main.cpp)
target_link_libraries(firmware_host PRIVATE spectrast_firmware_scene)
