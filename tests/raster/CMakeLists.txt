add_executable(raster_tests smoke_test.cpp)
target_link_libraries(raster_tests PRIVATE spectrast_geometry spectrast_platform GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(raster_tests PROPERTIES LABELS "raster")
