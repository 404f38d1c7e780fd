# The integer paths give the same bits on x86-64, aarch64 and armhf (label `cross`).
add_executable(determinism_golden golden.cpp)
target_link_libraries(determinism_golden PRIVATE spectrast_raster spectrast_warnings)
target_include_directories(determinism_golden PRIVATE ${PROJECT_SOURCE_DIR})

add_test(NAME integer_paths_bit_identical_across_architectures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cross_check.sh $<TARGET_FILE:determinism_golden>
                 $<TARGET_FILE:firmware_host> ${CMAKE_BINARY_DIR}/generated/firmware_scene.cpp
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cross)
set_tests_properties(integer_paths_bit_identical_across_architectures PROPERTIES
                     LABELS "cross;raster;spectral" TIMEOUT 900)
