# A consumer that takes spectrast as a subproject (add_subdirectory, as FetchContent does): it
# gets the libraries as spectrast::NAME and none of spectrast's tests, benchmarks, board images
# or -Werror. On a host it builds tests/install/consumer's program; for bare metal (the
# clang-cortex-m7 toolchain) a static library of it, the freestanding libraries compiled by clang.
cmake_minimum_required(VERSION 3.25)
project(spectrast_subproject_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
add_subdirectory(${SPECTRAST_SOURCE} spectrast EXCLUDE_FROM_ALL)

foreach(t runtime_tests raster_tests spectral_tests stability_tests bench_frame runtime_mps2)
  if(TARGET ${t})
    message(FATAL_ERROR "as a subproject spectrast defines its own target ${t}")
  endif()
endforeach()
if(SPECTRAST_WERROR)  # spectrast_warnings adds -Werror only when it is on
  message(FATAL_ERROR "as a subproject spectrast holds its code to -Werror")
endif()

if(CMAKE_CROSSCOMPILING)
  # No C library to link an image against here: the consumer is a library, its object code
  # clang's for the Cortex-M7, with spectrast's freestanding libraries beside it.
  add_library(consumer_frame STATIC ${SPECTRAST_SOURCE}/tests/install/consumer/frame.cpp)
  target_link_libraries(consumer_frame PRIVATE spectrast::runtime spectrast::spectral)
  add_custom_target(consumer_all ALL DEPENDS consumer_frame spectrast_runtime spectrast_raster
                                            spectrast_spectral)
else()
  add_executable(consumer_frame ${SPECTRAST_SOURCE}/tests/install/consumer/frame.cpp)
  target_link_libraries(consumer_frame PRIVATE spectrast::runtime)
endif()
