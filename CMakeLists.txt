cmake_minimum_required(VERSION 3.25)
project(spectrast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPECTRAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPECTRAST_BUILD_TESTS "Build the tests" ON)
option(SPECTRAST_BUILD_BENCH "Build the benchmarks" ON)
option(SPECTRAST_WERROR "Treat warnings as errors in our code" ON)
option(SPECTRAST_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(SPECTRAST_TILE_SIZE 32 CACHE STRING "Tile edge in pixels (16, 32 or 64)")

# Float results must not depend on whether the compiler fuses a*b+c: the same source gives the
# same bits on x86-64, aarch64 and armhf.
add_compile_options(-ffp-contract=off)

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

add_subdirectory(raster)
add_subdirectory(spectral)
add_subdirectory(platform)
add_subdirectory(geometry)
add_subdirectory(tools)
add_subdirectory(scene)
add_subdirectory(boards)
add_subdirectory(apps)

if(SPECTRAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPECTRAST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
