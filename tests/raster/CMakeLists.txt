# The reference rasterizer computes edge functions in 128-bit integers (__int128), which 32-bit
# targets (armhf) do not have: there the raster suites are left out, and the rasterizer's bits are
# checked against the host's by the determinism digests (tests/determinism) instead.
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("int main() { __int128 x = 1; return int(x >> 64); }"
                          SPECTRAST_HAVE_INT128)
if(NOT SPECTRAST_HAVE_INT128)
  message(STATUS "No __int128 on this target: the reference raster suites are not built")
  return()
endif()

set(RASTER_TEST_SOURCES
  reference_agreement_test.cpp
  watertight_test.cpp
  extreme_geometry_test.cpp
  determinism_test.cpp
  perspective_test.cpp
  depth_msaa_test.cpp
  direct_target_test.cpp
  tile_window_test.cpp
  immediate_test.cpp
  immediate_plane_test.cpp
)

# One suite per rasterizer build: the configured tile size, and the other allowed sizes, so the
# tile size stays a free compile-time parameter; and the configured size with the SIMD lanes off,
# so a host runs the scalar paths of the Cortex-M targets (block lanes, row scan) too.
# Further arguments: compile definitions of the suite.
function(spectrast_raster_suite suffix raster_lib)
  add_library(raster_test_support${suffix} STATIC reference_raster.cpp)
  target_include_directories(raster_test_support${suffix} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(raster_test_support${suffix} PUBLIC ${ARGN})
  target_link_libraries(raster_test_support${suffix} PUBLIC ${raster_lib} spectrast_warnings)

  add_executable(raster_tests${suffix} ${RASTER_TEST_SOURCES})
  target_link_libraries(raster_tests${suffix} PRIVATE raster_test_support${suffix}
                        spectrast_geometry spectrast_platform_core spectrast_spectral_data GTest::gtest_main spectrast_warnings)
  gtest_discover_tests(raster_tests${suffix} TEST_PREFIX "tile${suffix}." PROPERTIES LABELS "raster")
endfunction()

spectrast_raster_suite("" spectrast_raster)
if(SPECTRAST_HOST_TOOLS)
  spectrast_raster_suite("_scalar" spectrast_raster SPECTRAST_SIMD_LANES=0)
endif()
# (Cross builds run the configured size only: qemu-user makes each suite minutes long.)
foreach(tile 16 64)
  if(NOT SPECTRAST_HOST_TOOLS)
    break()
  endif()
  if(NOT tile EQUAL SPECTRAST_TILE_SIZE)
    spectrast_add_raster(spectrast_raster_t${tile} ${tile})
    spectrast_raster_suite("_t${tile}" spectrast_raster_t${tile})
  endif()
endforeach()

add_executable(raster_unit_tests unit_test.cpp block_lanes_test.cpp cluster_cull_test.cpp)
target_link_libraries(raster_unit_tests PRIVATE raster_test_support spectrast_geometry
                      spectrast_platform_core GTest::gtest_main spectrast_warnings)
gtest_discover_tests(raster_unit_tests PROPERTIES LABELS "unit")

# The tile contract refuses a hook that is named but not defined as such, or defined but not
# named (raster/tile_contract.h): each mistake fails to compile, with the contract's message.
foreach(kind 1 2)
  add_library(tile_contract_mistake_${kind} OBJECT EXCLUDE_FROM_ALL contract/misspelt_hook.cpp)
  target_compile_definitions(tile_contract_mistake_${kind} PRIVATE KIND=${kind})
  target_include_directories(tile_contract_mistake_${kind} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME a_misspelt_tile_hook_does_not_compile_${kind}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target
                   tile_contract_mistake_${kind})
  set_tests_properties(a_misspelt_tile_hook_does_not_compile_${kind} PROPERTIES
                       LABELS "raster" TIMEOUT 300 RESOURCE_LOCK build_tree
                       PASS_REGULAR_EXPRESSION "shade_to.*go together")
endforeach()
