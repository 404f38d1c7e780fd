add_executable(stability_tests stability_test.cpp)
target_link_libraries(stability_tests PRIVATE spectrast_cli spectrast_verify GTest::gtest spectrast_warnings)
# One process: the cases share their set-up (a million-triangle fan among them), and each is still
# its own GoogleTest test in the output.
add_test(NAME stability_cases COMMAND stability_tests)
set_tests_properties(stability_cases PROPERTIES LABELS "stability" TIMEOUT 900)
