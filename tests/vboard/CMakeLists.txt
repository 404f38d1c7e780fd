# The virtual board (label `board`): Debian's arm64 kernel under qemu-system-aarch64 running the
# aarch64 firmware from the `aarch64` preset's build.
add_executable(vboard_expected_screen expected_screen.cpp)
target_compile_definitions(vboard_expected_screen PRIVATE
                           SPECTRAST_VBOARD_PROFILE="${PROJECT_SOURCE_DIR}/boards/qemu-virt-a53.json")
target_link_libraries(vboard_expected_screen PRIVATE spectrast_boards spectrast_runtime_display
                      spectrast_warnings)
set(SPECTRAST_AARCH64_BUILD ${PROJECT_SOURCE_DIR}/build-aarch64 CACHE PATH
    "The aarch64 preset's build, whose spectrast-board the virtual board boots")
add_test(NAME virtual_board_shows_the_hosts_frame_and_pulses_frame_done
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vboard.sh ${SPECTRAST_AARCH64_BUILD}/boards/spectrast-board
                 $<TARGET_FILE:vboard_expected_screen> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/vboard 3)
set_tests_properties(virtual_board_shows_the_hosts_frame_and_pulses_frame_done PROPERTIES
                     LABELS "board" TIMEOUT 1500)
# Without the downloaded kernel and busybox the test says how to get them, and needs no network.
add_test(NAME virtual_board_without_its_packages_says_how_to_get_them
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vboard.sh ${SPECTRAST_AARCH64_BUILD}/boards/spectrast-board
                 $<TARGET_FILE:vboard_expected_screen> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/vboard-nocache 1)
set_tests_properties(virtual_board_without_its_packages_says_how_to_get_them PROPERTIES
                     LABELS "board" TIMEOUT 60
                     ENVIRONMENT "SPECTRAST_VBOARD_CACHE=${PROJECT_BINARY_DIR}/no-such-vboard-cache"
                     PASS_REGULAR_EXPRESSION "is missing: run scripts/bootstrap.sh --all")
