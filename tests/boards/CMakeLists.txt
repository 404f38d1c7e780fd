add_executable(board_tests simulator_test.cpp)
target_compile_definitions(board_tests PRIVATE SPECTRAST_SIM="$<TARGET_FILE:spectrast-sim>"
                           SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
add_dependencies(board_tests spectrast-sim)
target_link_libraries(board_tests PRIVATE spectrast_cli GTest::gtest_main spectrast_warnings)
gtest_discover_tests(board_tests PROPERTIES LABELS "sim")
