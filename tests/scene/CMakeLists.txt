add_executable(scene_tests cli_errors_test.cpp render_test.cpp)
target_compile_definitions(scene_tests PRIVATE SPECTRAST_BINARY="$<TARGET_FILE:spectrast>")
add_dependencies(scene_tests spectrast)
target_link_libraries(scene_tests PRIVATE spectrast_cli raster_test_support GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(scene_tests PROPERTIES LABELS "scene")
