# platform/: everything that touches the OS (threads, files, devices).
#
# spectrast_platform_core needs only Linux and libgpiod, so the aarch64 and armhf cross builds
# have it too: threads, atomic files, the displays (mapped region, fbdev), GPIO (libgpiod, the
# simulator's VCD). spectrast_spectral_data reads spectral data files with lcms2.
# spectrast_platform adds what the desktop tools use from Debian's libraries: PNG, OpenEXR, SDL2.
find_package(Threads REQUIRED)
find_path(GPIOD_INCLUDE_DIR gpiod.h REQUIRED)
# The static archive where there is one: a board's firmware image carries its GPIO library.
find_library(GPIOD_LIBRARY NAMES libgpiod.a gpiod REQUIRED)

add_library(spectrast_platform_core STATIC thread_pool.cpp atomic_file.cpp child_process.cpp plan_report.cpp
            pixel_format.cpp mapped_display.cpp fbdev_display.cpp vcd.cpp gpiod_lines.cpp)
target_include_directories(spectrast_platform_core PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${GPIOD_INCLUDE_DIR})
target_link_libraries(spectrast_platform_core PUBLIC Threads::Threads spectrast_spectral
                      ${GPIOD_LIBRARY} PRIVATE spectrast_warnings)

# Spectral data files (CGATS through lcms2) and CIEDE2000: the tests need them on every target.
find_path(LCMS2_INCLUDE_DIR lcms2.h REQUIRED)
find_library(LCMS2_LIBRARY NAMES lcms2 REQUIRED)
add_library(spectrast_spectral_data STATIC spectral_data.cpp color_difference.cpp install_paths.cpp)
target_compile_definitions(spectrast_spectral_data PRIVATE
                           SPECTRAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(spectrast_spectral_data PUBLIC ${PROJECT_SOURCE_DIR} ${LCMS2_INCLUDE_DIR})
target_link_libraries(spectrast_spectral_data PUBLIC spectrast_spectral ${LCMS2_LIBRARY}
                      PRIVATE spectrast_warnings)

if(NOT SPECTRAST_HOST_TOOLS)
  return()
endif()

find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(SDL2 REQUIRED)

add_library(spectrast_platform STATIC png_writer.cpp image_decode.cpp exr_file.cpp sdl_display.cpp)
target_include_directories(spectrast_platform PUBLIC ${PROJECT_SOURCE_DIR})
# platform/ uses raster/ headers only where they do not depend on the tile size, so programs
# choose which build of the rasterizer (spectrast_raster, or a tile-size variant) they link.
target_link_libraries(spectrast_platform PUBLIC spectrast_platform_core spectrast_spectral_data
                      PNG::PNG JPEG::JPEG OpenEXR::OpenEXR SDL2::SDL2
                      spectrast_spectral PRIVATE spectrast_warnings)
