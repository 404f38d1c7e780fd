find_package(JPEG REQUIRED)
add_executable(scene_tests cli_errors_test.cpp render_test.cpp parallel_setup_test.cpp
                           obj_loader_test.cpp obj_mtl_test.cpp gltf_loader_test.cpp gltf_scene_test.cpp
                           texture_test.cpp)
target_compile_definitions(scene_tests PRIVATE SPECTRAST_BINARY="$<TARGET_FILE:spectrast>"
                           SPECTRAST_SOURCE="${PROJECT_SOURCE_DIR}")
add_dependencies(scene_tests spectrast)
target_link_libraries(scene_tests PRIVATE spectrast_cli raster_test_support GTest::gtest_main JPEG::JPEG
                      spectrast_warnings)
gtest_discover_tests(scene_tests PROPERTIES LABELS "scene")

add_test(NAME example_scenes_match_the_schema
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(example_scenes_match_the_schema PROPERTIES LABELS "scene")

add_test(NAME example_scenes_render
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_examples.sh $<TARGET_FILE:spectrast> ${PROJECT_SOURCE_DIR})
set_tests_properties(example_scenes_render PROPERTIES LABELS "scene")

add_test(NAME exr_reads_in_exrheader_and_oiiotool
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/third_party_readers.sh $<TARGET_FILE:spectrast> ${PROJECT_SOURCE_DIR})
set_tests_properties(exr_reads_in_exrheader_and_oiiotool PROPERTIES LABELS "scene")
