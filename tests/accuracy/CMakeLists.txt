add_executable(accuracy_tests accuracy_test.cpp)
target_compile_definitions(accuracy_tests PRIVATE SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
target_link_libraries(accuracy_tests PRIVATE spectrast_cli GTest::gtest_main spectrast_warnings)
gtest_discover_tests(accuracy_tests PROPERTIES LABELS "accuracy")

# The report command end to end: CSV, Markdown and plots written.
add_test(NAME report_command_writes_csv_markdown_and_plots
         COMMAND sh -c "rm -rf report-test && $<TARGET_FILE:spectrast> report --out report-test --quick --repeats 1 --width 48 --height 36 && test -s report-test/report.csv && test -s report-test/report.md && test -s report-test/tcs-d65.png && test -s report-test/overview.png")
set_tests_properties(report_command_writes_csv_markdown_and_plots PROPERTIES LABELS "accuracy")
