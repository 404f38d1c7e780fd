# boards/: board profiles, the firmware frame loop, the firmware image and its entry points.
add_library(spectrast_boards STATIC board_profile.cpp firmware_loop.cpp board_io.cpp)
target_include_directories(spectrast_boards PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_boards PUBLIC spectrast_json spectrast_platform_core
                      PRIVATE spectrast_warnings)

add_subdirectory(firmware)
add_executable(firmware_host firmware/host_main.cpp)
target_link_libraries(firmware_host PRIVATE spectrast_firmware_scene)
add_executable(firmware_host_budget firmware/host_main.cpp)
target_link_libraries(firmware_host_budget PRIVATE spectrast_firmware_budget)
# The firmware component's sequence from its pack file (the MPS2 images' frames to compare).
add_executable(runtime_sequence firmware/sequence_host.cpp)
# The firmware component on a board's display: the simulator's and the Linux boards' frame.
add_library(spectrast_runtime_display STATIC runtime_display.cpp)
target_link_libraries(spectrast_runtime_display PUBLIC spectrast_sequence spectrast_platform_core
                      PRIVATE spectrast_warnings)
target_link_libraries(runtime_sequence PRIVATE spectrast_sequence spectrast_warnings)

# The firmware on a Linux board: fbdev display, libgpiod lines. Cross builds link it statically
# so the image runs from an initramfs with nothing else in it.
add_executable(spectrast-board linux/board_main.cpp)
target_link_libraries(spectrast-board PRIVATE spectrast_boards spectrast_firmware_scene
                      spectrast_runtime_display spectrast_version spectrast_warnings)
if(CMAKE_CROSSCOMPILING)
  target_link_options(spectrast-board PRIVATE -static)
  target_link_options(firmware_host PRIVATE -static)
  target_link_options(firmware_host_budget PRIVATE -static)
  target_link_options(runtime_sequence PRIVATE -static)
endif()
