# Soak runs, bounded in time (a few minutes in all) and not in the default run: the default and
# asan test presets exclude the label; `ctest --preset soak` (or scripts/soak.sh) runs them.
add_test(NAME soak_simulator_memory_and_descriptors_stay_flat_over_10000_frames
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_memory_flat.sh $<TARGET_FILE:spectrast-sim>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/soak/sim 10000)
add_test(NAME soak_board_presents_every_frame_when_the_tearing_effect_never_comes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_te_missing.sh $<TARGET_FILE:spectrast-board>
                 ${PROJECT_BINARY_DIR}/soak/board 1000)
add_test(NAME soak_large_frames_fit_their_stated_memory_or_fail_clearly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/large_frames.sh $<TARGET_FILE:spectrast>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/soak/large)
set_tests_properties(soak_simulator_memory_and_descriptors_stay_flat_over_10000_frames
                     soak_board_presents_every_frame_when_the_tearing_effect_never_comes
                     soak_large_frames_fit_their_stated_memory_or_fail_clearly
                     PROPERTIES LABELS "soak" TIMEOUT 600)
