set(RASTER_TEST_SOURCES
  reference_agreement_test.cpp
  watertight_test.cpp
  extreme_geometry_test.cpp
  determinism_test.cpp
  perspective_test.cpp
  depth_msaa_test.cpp
)

add_library(raster_test_support STATIC reference_raster.cpp)
target_include_directories(raster_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raster_test_support PUBLIC spectrast_raster spectrast_warnings)

add_executable(raster_tests ${RASTER_TEST_SOURCES})
target_link_libraries(raster_tests PRIVATE raster_test_support spectrast_geometry spectrast_platform
                      GTest::gtest_main spectrast_warnings)
gtest_discover_tests(raster_tests PROPERTIES LABELS "raster")
