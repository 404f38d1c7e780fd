cmake_minimum_required(VERSION 3.25)
project(spectrast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

# As a subproject (add_subdirectory, FetchContent: PROJECT_IS_TOP_LEVEL is false) spectrast builds
# its libraries and programs only: no tests, benchmarks or board images, and no -Werror, which a
# consumer's newer compiler could turn against it.
option(SPECTRAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPECTRAST_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(SPECTRAST_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SPECTRAST_BUILD_BOARDS "Bare metal: build the MPS2 images" ${PROJECT_IS_TOP_LEVEL})
option(SPECTRAST_WERROR "Treat warnings as errors in our code" ${PROJECT_IS_TOP_LEVEL})
option(SPECTRAST_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(SPECTRAST_TILE_SIZE 32 CACHE STRING "Tile edge in pixels (16, 32 or 64)")

# What this build is for (cmake/toolchains/ and the presets choose it):
#   host        everything: the tools, the command, the simulator, the tests and benches;
#   Linux cross (aarch64, armhf) the freestanding layers, platform_core, the board firmware and
#               the unit tests that need no desktop libraries, run under qemu-user;
#   bare metal  (cortex-m3, cortex-m7) raster/, spectral/ and the firmware image.
# Cross builds take the build-time generated sources (builtin spectra, the baked firmware scene)
# from a host build, which makes them with host tools.
if(CMAKE_CROSSCOMPILING)
  set(SPECTRAST_HOST_TOOLS OFF)
else()
  set(SPECTRAST_HOST_TOOLS ON)
endif()
set(SPECTRAST_BARE_METAL OFF)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(SPECTRAST_BARE_METAL ON)
endif()
set(SPECTRAST_HOST_BUILD ${PROJECT_SOURCE_DIR}/build CACHE PATH
    "The host build whose generated sources a cross build compiles")
if(SPECTRAST_HOST_TOOLS)
  set(SPECTRAST_GENERATED ${PROJECT_BINARY_DIR}/generated)
else()
  set(SPECTRAST_GENERATED ${SPECTRAST_HOST_BUILD}/generated)
  set(needed builtin_tables.cpp firmware_scene.cpp firmware_budget.cpp mcu_sequence_pack.cpp)
  if(SPECTRAST_BARE_METAL AND NOT SPECTRAST_BUILD_BOARDS)
    set(needed "")  # the freestanding libraries alone
  endif()
  foreach(f ${needed})
    if(NOT EXISTS ${SPECTRAST_GENERATED}/${f})
      message(FATAL_ERROR "${SPECTRAST_GENERATED}/${f} is missing: build the host first "
                          "(cmake --preset default && cmake --build build), or set "
                          "SPECTRAST_HOST_BUILD to a host build")
    endif()
  endforeach()
  # Without the host's tests and benches (they need the desktop libraries).
  set(SPECTRAST_BUILD_BENCH OFF CACHE BOOL "" FORCE)
endif()

# The version and source revision the programs print (--version), fixed at configure time.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                OUTPUT_VARIABLE SPECTRAST_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPECTRAST_REVISION)
  set(SPECTRAST_REVISION "unknown")
endif()
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/version/spectrast_version.h @ONLY)
add_library(spectrast_version INTERFACE)
target_include_directories(spectrast_version INTERFACE ${PROJECT_BINARY_DIR}/version)

# Float results must not depend on whether the compiler fuses a*b+c: the same source gives the
# same bits on x86-64, aarch64 and armhf.
add_compile_options(-ffp-contract=off)
# Nothing reads errno or the floating-point exception flags: without these, sqrt keeps a call to
# libm beside its instruction and a division may not be computed on both sides of a select,
# which stops loops from vectorising (spectral/bake_block.h). The results are the same IEEE
# operations either way.
add_compile_options(-fno-math-errno -fno-trapping-math)
# The block kernels' 8-lane vectors (spectral/lanes.h) pass by value between inline functions
# only, so GCC's note that such a call's ABI differs with AVX concerns no call that exists.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-psabi)
endif()

if(SPECTRAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Our own code: strict warnings. Third-party headers come in as SYSTEM and are not held to them.
add_library(spectrast_warnings INTERFACE)
target_compile_options(spectrast_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SPECTRAST_WERROR}>:-Werror>)

if(SPECTRAST_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The freestanding layer: no exceptions, no RTTI, no OS (checked by tests/freestanding_check.sh).
add_library(spectrast_freestanding INTERFACE)
target_compile_options(spectrast_freestanding INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)

if(SPECTRAST_BUILD_TESTS)
  enable_testing()
endif()

include(cmake/bare_metal_tuning.cmake)
add_subdirectory(raster)
add_subdirectory(runtime)
add_subdirectory(spectral)
if(SPECTRAST_BARE_METAL)
  if(SPECTRAST_BUILD_BOARDS)
    add_subdirectory(boards/firmware)
    add_subdirectory(boards/mps2)
  endif()
  include(cmake/install.cmake)
  return()
endif()
add_subdirectory(platform)
add_subdirectory(geometry)
add_subdirectory(scene)
if(SPECTRAST_HOST_TOOLS)
  add_subdirectory(tools)
else()
  add_library(spectrast_builtin_tables STATIC ${SPECTRAST_GENERATED}/builtin_tables.cpp)
  target_include_directories(spectrast_builtin_tables PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spectrast>)
  target_link_libraries(spectrast_builtin_tables PUBLIC spectrast_spectral
                        PRIVATE $<BUILD_INTERFACE:spectrast_freestanding>)
  add_library(spectrast::builtin_tables ALIAS spectrast_builtin_tables)
endif()
add_subdirectory(boards)
if(SPECTRAST_HOST_TOOLS)
  add_subdirectory(verify)
  add_subdirectory(apps)
endif()
include(cmake/install.cmake)

if(SPECTRAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SPECTRAST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
