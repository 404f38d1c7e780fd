if(SPECTRAST_HOST_TOOLS)
  find_package(GTest REQUIRED)
else()
  # Cross builds compile Debian's GoogleTest sources (package googletest) for the target.
  # (Its CMake project defines the GTest:: names itself.)
  add_subdirectory(/usr/src/googletest ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
endif()
include(GoogleTest)

add_subdirectory(raster)

add_test(NAME raster_is_freestanding
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check.sh ${CMAKE_NM}
                 $<TARGET_FILE:spectrast_raster_freestanding_check>)
set_tests_properties(raster_is_freestanding PROPERTIES LABELS "unit;raster")
add_subdirectory(spectral)

add_test(NAME spectral_is_freestanding
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check.sh ${CMAKE_NM}
                 $<TARGET_FILE:spectrast_spectral_freestanding_check>)
set_tests_properties(spectral_is_freestanding PROPERTIES LABELS "unit;spectral")

add_test(NAME builtin_tables_are_freestanding
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check.sh ${CMAKE_NM}
                 $<TARGET_FILE:spectrast_builtin_tables>)
set_tests_properties(builtin_tables_are_freestanding PROPERTIES LABELS "unit;spectral")
add_subdirectory(determinism)
add_subdirectory(boards)
if(SPECTRAST_HOST_TOOLS)
  add_subdirectory(scene)
  add_subdirectory(runtime)
  add_subdirectory(accuracy)
  add_subdirectory(stability)
  add_subdirectory(fuzz)
  add_subdirectory(vboard)
  add_subdirectory(soak)
  # The figures README.md and docs/ quote are those of the recorded scripts/bench.sh run.
  add_test(NAME docs_quote_the_recorded_bench_run
           COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/figures.py check)
  add_test(NAME figures_tool_checks_and_writes_spans
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/figures_test.sh
                   ${PROJECT_SOURCE_DIR}/bench/figures.py)
  add_test(NAME docs_embedding_lists_the_component_sources
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/component_list_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_quote_the_recorded_bench_run figures_tool_checks_and_writes_spans
                       docs_embedding_lists_the_component_sources PROPERTIES LABELS "unit")
  add_test(NAME programs_print_their_version
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_check.sh ${PROJECT_VERSION}
                   $<TARGET_FILE:spectrast> $<TARGET_FILE:spectrast-sim>
                   $<TARGET_FILE:spectrast-board> $<TARGET_FILE:pack_assets>)
  set_tests_properties(programs_print_their_version PROPERTIES LABELS "unit")
  add_test(NAME programs_exit_with_the_documented_codes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:spectrast>
                   $<TARGET_FILE:spectrast-sim> $<TARGET_FILE:spectrast-board>
                   $<TARGET_FILE:pack_assets> ${PROJECT_BINARY_DIR}/exit_codes)
  set_tests_properties(programs_exit_with_the_documented_codes PROPERTIES LABELS "unit")
  # The embedding guide's example (docs/embedding.md), built with the compilers alone.
  add_test(NAME embed_example_builds_with_the_compilers_alone_and_draws_the_same_frames
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/embed/embed_example.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:pack_assets> ${PROJECT_BINARY_DIR}/embed_example)
  set_tests_properties(embed_example_builds_with_the_compilers_alone_and_draws_the_same_frames
                       PROPERTIES LABELS "firmware" TIMEOUT 600)
  # Installed, moved, and used from the prefix alone; consumers by find_package, pkg-config and
  # add_subdirectory (tests/install/install_test.sh).
  add_test(NAME installed_prefix_renders_reports_simulates_and_builds_consumers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/install_test)
  set_tests_properties(installed_prefix_renders_reports_simulates_and_builds_consumers
                       PROPERTIES LABELS "install" TIMEOUT 600)
  # The freestanding libraries as a subproject of a clang-built Cortex-M7 project.
  add_test(NAME subproject_builds_the_freestanding_libraries_with_clang_for_cortex_m7
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/subproject/clang_cortex_m7.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/subproject_clang_m7)
  set_tests_properties(subproject_builds_the_freestanding_libraries_with_clang_for_cortex_m7
                       PROPERTIES LABELS "install" TIMEOUT 600)
endif()
