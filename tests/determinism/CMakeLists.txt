# The integer paths give the same bits on x86-64, aarch64 and armhf (label `cross`): the cross
# presets run the cross-built golden digests under qemu-user against the host build's.
add_executable(determinism_golden golden.cpp)
target_link_libraries(determinism_golden PRIVATE spectrast_raster spectrast_warnings)
target_include_directories(determinism_golden PRIVATE ${PROJECT_SOURCE_DIR})

if(NOT SPECTRAST_HOST_TOOLS)
  add_test(NAME integer_paths_bit_identical_to_the_host
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_output.sh
                   ${SPECTRAST_HOST_BUILD}/tests/determinism/determinism_golden --
                   ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:determinism_golden>)
  set_tests_properties(integer_paths_bit_identical_to_the_host PROPERTIES
                       LABELS "cross;raster;spectral" TIMEOUT 600)
endif()
