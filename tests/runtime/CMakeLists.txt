# The firmware component (runtime/) on the host, with its packer (tools/asset_packer.cpp).
add_executable(runtime_tests runtime_test.cpp spectrum_bake_test.cpp draw_order_test.cpp
                             packed_normal_test.cpp lobe_bound_test.cpp)
target_compile_definitions(runtime_tests PRIVATE SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
target_link_libraries(runtime_tests PRIVATE spectrast_packer spectrast_sequence spectrast_cli
                      GTest::gtest_main spectrast_warnings)
gtest_discover_tests(runtime_tests PROPERTIES LABELS "unit;firmware" DISCOVERY_TIMEOUT 60)
