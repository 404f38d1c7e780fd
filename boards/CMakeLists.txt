# boards/: board profiles, the firmware frame loop, and (issue 5) toolchains and entry points.
add_library(spectrast_boards STATIC board_profile.cpp firmware_loop.cpp)
target_include_directories(spectrast_boards PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_boards PUBLIC spectrast_scene PRIVATE spectrast_warnings)
