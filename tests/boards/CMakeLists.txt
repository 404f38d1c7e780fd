# Host and cross builds: the fbdev display against a fake driver, the firmware against the host.
add_executable(fbdev_tests fbdev_test.cpp)
target_link_libraries(fbdev_tests PRIVATE spectrast_platform_core GTest::gtest_main spectrast_warnings)
gtest_discover_tests(fbdev_tests PROPERTIES LABELS "unit;boards")

if(NOT SPECTRAST_HOST_TOOLS)
  # The cross-built firmware image under qemu-user prints the frame hash of the host's image.
  add_test(NAME firmware_hash_equals_the_hosts
           COMMAND ${PROJECT_SOURCE_DIR}/tests/determinism/same_output.sh
                   ${SPECTRAST_HOST_BUILD}/boards/firmware_host --
                   ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:firmware_host>)
  set_tests_properties(firmware_hash_equals_the_hosts PROPERTIES LABELS "cross;firmware" TIMEOUT 600)
  # The firmware component's sequence, both vertex stages, against the host's frames.
  foreach(stage float fixed)
    set(args ${SPECTRAST_GENERATED}/mcu_sequence.spak strips 32 ${stage})
    add_test(NAME runtime_sequence_${stage}_equals_the_hosts
             COMMAND ${PROJECT_SOURCE_DIR}/tests/determinism/same_output.sh
                     ${SPECTRAST_HOST_BUILD}/boards/runtime_sequence ${args} --
                     ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:runtime_sequence> ${args})
    set_tests_properties(runtime_sequence_${stage}_equals_the_hosts PROPERTIES
                         LABELS "cross;firmware" TIMEOUT 900)
  endforeach()
  return()
endif()

add_executable(board_tests simulator_test.cpp sim_firmware_test.cpp)
target_compile_definitions(board_tests PRIVATE SPECTRAST_SIM="$<TARGET_FILE:spectrast-sim>"
                           SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}"
                           SPECTRAST_RUNTIME_SEQUENCE="$<TARGET_FILE:runtime_sequence>"
                           SPECTRAST_SEQUENCE_PACK="${SPECTRAST_GENERATED}/mcu_sequence.spak")
add_dependencies(board_tests spectrast-sim runtime_sequence spectrast_sequence_pack)
target_link_libraries(board_tests PRIVATE spectrast_cli spectrast_runtime_display GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(board_tests PROPERTIES LABELS "sim")

add_executable(firmware_tests firmware_test.cpp)
target_compile_definitions(firmware_tests PRIVATE SPECTRAST_FIRMWARE_HOST="$<TARGET_FILE:firmware_host>"
                           SPECTRAST_FIRMWARE_SCENE="${SPECTRAST_FIRMWARE_SCENE}"
                           SPECTRAST_FIRMWARE_NUMERIC="fixed")
add_dependencies(firmware_tests firmware_host)
target_link_libraries(firmware_tests PRIVATE spectrast_cli spectrast_firmware_scene GTest::gtest_main
                      spectrast_warnings)
gtest_discover_tests(firmware_tests PROPERTIES LABELS "firmware")

# The same checks on the microcontroller budget's image (the microcontroller tier).
add_executable(firmware_budget_tests firmware_test.cpp)
target_compile_definitions(firmware_budget_tests PRIVATE
                           SPECTRAST_FIRMWARE_HOST="$<TARGET_FILE:firmware_host_budget>"
                           SPECTRAST_FIRMWARE_SCENE="${PROJECT_SOURCE_DIR}/scenes/bench/mcu-20k.json"
                           SPECTRAST_FIRMWARE_NUMERIC="fixed-mcu" SPECTRAST_FIRMWARE_BUDGET)
add_dependencies(firmware_budget_tests firmware_host_budget)
target_link_libraries(firmware_budget_tests PRIVATE spectrast_cli spectrast_firmware_budget
                      GTest::gtest_main spectrast_warnings)
gtest_discover_tests(firmware_budget_tests TEST_PREFIX "budget." PROPERTIES LABELS "firmware")

add_test(NAME simulator_opens_an_sdl2_window_under_xvfb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_window.sh $<TARGET_FILE:spectrast-sim> ${PROJECT_SOURCE_DIR})
# libX11 and the SDL video driver keep allocations until exit that are not ours to free: leak
# checking is off for this one test (AddressSanitizer's other checks stay on).
set_tests_properties(simulator_opens_an_sdl2_window_under_xvfb PROPERTIES LABELS "sim" TIMEOUT 180
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

add_executable(board_app_tests board_app_test.cpp)
target_compile_definitions(board_app_tests PRIVATE SPECTRAST_BOARD="$<TARGET_FILE:spectrast-board>"
                           SPECTRAST_FIRMWARE_SCENE="${SPECTRAST_FIRMWARE_SCENE}"
                           SPECTRAST_RUNTIME_SEQUENCE="$<TARGET_FILE:runtime_sequence>"
                           SPECTRAST_SEQUENCE_PACK="${SPECTRAST_GENERATED}/mcu_sequence.spak")
add_dependencies(board_app_tests spectrast-board runtime_sequence spectrast_sequence_pack)
target_link_libraries(board_app_tests PRIVATE spectrast_cli spectrast_firmware_scene
                      GTest::gtest_main spectrast_warnings)
gtest_discover_tests(board_app_tests PROPERTIES LABELS "boards")
