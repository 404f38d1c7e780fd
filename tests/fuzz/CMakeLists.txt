# Fuzz targets. With SPECTRAST_FUZZ (clang, scripts/fuzz.sh) each links libFuzzer; in every build
# each also runs as a regression over its corpus (seeds and past findings) under CTest.
set(fuzz_targets scene obj gltf spectrum raster asset_pack image)
foreach(t ${fuzz_targets})
  set(libs spectrast_cli)
  if(t STREQUAL "raster")
    set(libs spectrast_raster)
  elseif(t STREQUAL "asset_pack")
    set(libs spectrast_sequence)
  endif()
  add_executable(fuzz_regression_${t} fuzz_${t}.cpp regression_main.cpp)
  target_link_libraries(fuzz_regression_${t} PRIVATE ${libs} spectrast_warnings)
  add_test(NAME fuzz_regression_${t} COMMAND fuzz_regression_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_regression_${t} PROPERTIES LABELS "fuzz")
  if(SPECTRAST_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${libs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The asset pack target's seed is the packer's output for asset_pack_seed.json, with its spectra:
# regenerate it with `pack_assets tests/fuzz/asset_pack_seed.json
# tests/fuzz/corpus/asset_pack/box-point-light.spak --spectra` when the pack layout changes (this
# test fails until then, so the seed cannot go stale). power-table-out-of-range.spak is the same
# bytes with the first cos^n table's values 0 to 3 set past 2^30 and the checksum made right.
add_test(NAME fuzz_asset_pack_seed_is_the_packers_output
         COMMAND ${CMAKE_COMMAND} -DPACKER=$<TARGET_FILE:pack_assets>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/asset_pack_seed.json
                 -DSEED=${CMAKE_CURRENT_SOURCE_DIR}/corpus/asset_pack/box-point-light.spak
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/asset_pack_seed.spak -DOPTIONS=--spectra
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_pack.cmake)
set_tests_properties(fuzz_asset_pack_seed_is_the_packers_output PROPERTIES LABELS "fuzz")
