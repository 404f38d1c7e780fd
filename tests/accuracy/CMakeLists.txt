add_executable(accuracy_tests accuracy_test.cpp rgb_uplift_test.cpp)
target_compile_definitions(accuracy_tests PRIVATE SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
target_link_libraries(accuracy_tests PRIVATE spectrast_cli spectrast_verify spectrast_uplift_tables GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(accuracy_tests PROPERTIES LABELS "accuracy")

# The report command end to end: CSV, Markdown and plots written.
add_test(NAME report_command_writes_csv_markdown_and_plots
         COMMAND sh -c "rm -rf report-test && $<TARGET_FILE:spectrast> report --out report-test --quick --repeats 1 --width 48 --height 36 && test -s report-test/report.csv && test -s report-test/report.md && test -s report-test/tcs-d65.png && test -s report-test/overview.png")
set_tests_properties(report_command_writes_csv_markdown_and_plots PROPERTIES LABELS "accuracy")
# A user's own scene, into a folder whose name has a space and a `;`: the plot script gets it as
# one argument (no shell), so the folder is written and no command runs.
add_test(NAME report_takes_the_users_scenes_and_any_folder_name
         COMMAND sh -c "rm -rf 'report user' && mkdir 'report user' && cd 'report user' && $<TARGET_FILE:spectrast> report ${PROJECT_SOURCE_DIR}/scenes/mcu-sequence.json --out 'out dir;touch injected' --repeats 1 --width 32 --height 24 && test -s 'out dir;touch injected/report.csv' && test -s 'out dir;touch injected/mcu-sequence.png' && test ! -e injected && grep -q '^mcu-sequence,' 'out dir;touch injected/report.csv'")
set_tests_properties(report_takes_the_users_scenes_and_any_folder_name PROPERTIES LABELS "accuracy")
