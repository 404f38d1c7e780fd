# boards/: board profiles, the firmware frame loop, the firmware image and its entry points.
add_library(spectrast_boards STATIC board_profile.cpp firmware_loop.cpp board_io.cpp)
target_include_directories(spectrast_boards PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_boards PUBLIC spectrast_json spectrast_platform_core
                      PRIVATE spectrast_warnings)

# Firmware: a scene baked at build time, rendered with the fixed-point path into the display's
# pixel layout. The host build bakes it (and runs it in tests); cross builds compile the host's
# baked source (SPECTRAST_GENERATED).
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
add_library(spectrast_firmware_scene STATIC ${firmware_scene_cpp} firmware/render_frame.cpp)
target_include_directories(spectrast_firmware_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_firmware_scene PUBLIC spectrast_raster PRIVATE spectrast_freestanding)
add_executable(firmware_host firmware/host_main.cpp)
target_link_libraries(firmware_host PRIVATE spectrast_firmware_scene)

# The firmware on a Linux board: fbdev display, libgpiod lines. Cross builds link it statically
# so the image runs from an initramfs with nothing else in it.
add_executable(spectrast-board linux/board_main.cpp)
target_link_libraries(spectrast-board PRIVATE spectrast_boards spectrast_firmware_scene
                      spectrast_warnings)
if(CMAKE_CROSSCOMPILING)
  target_link_options(spectrast-board PRIVATE -static)
  target_link_options(firmware_host PRIVATE -static)
endif()
