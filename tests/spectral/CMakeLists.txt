add_executable(spectral_tests colorimetry_test.cpp fresnel_test.cpp plan_test.cpp shading_test.cpp fixed_test.cpp fixed_division_test.cpp fast_kernel_test.cpp interpolate_test.cpp mcu_kernel_test.cpp spot_test.cpp dome_test.cpp variant_test.cpp srgb8_test.cpp
                              builtin_tables_test.cpp spectrum_test.cpp stability_test.cpp)
target_link_libraries(spectral_tests PRIVATE spectrast_spectral spectrast_platform_core spectrast_spectral_data spectrast_builtin_tables
                      GTest::gtest_main spectrast_warnings)
gtest_discover_tests(spectral_tests PROPERTIES LABELS "spectral")
