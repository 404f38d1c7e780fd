add_executable(board_tests simulator_test.cpp)
target_compile_definitions(board_tests PRIVATE SPECTRAST_SIM="$<TARGET_FILE:spectrast-sim>"
                           SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
add_dependencies(board_tests spectrast-sim)
target_link_libraries(board_tests PRIVATE spectrast_cli GTest::gtest_main spectrast_warnings)
gtest_discover_tests(board_tests PROPERTIES LABELS "sim")

add_executable(firmware_tests firmware_test.cpp)
target_compile_definitions(firmware_tests PRIVATE SPECTRAST_FIRMWARE_HOST="$<TARGET_FILE:firmware_host>"
                           SPECTRAST_FIRMWARE_SCENE="${SPECTRAST_FIRMWARE_SCENE}")
add_dependencies(firmware_tests firmware_host)
target_link_libraries(firmware_tests PRIVATE spectrast_cli spectrast_firmware_scene GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(firmware_tests PROPERTIES LABELS "firmware")
