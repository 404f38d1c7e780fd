# platform/: everything that touches the OS (threads, files, devices).
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(SDL2 REQUIRED)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)

add_library(spectrast_platform STATIC thread_pool.cpp png_writer.cpp atomic_file.cpp
            spectral_data.cpp plan_report.cpp exr_file.cpp pixel_format.cpp mapped_display.cpp
            sdl_display.cpp vcd.cpp color_difference.cpp fbdev_display.cpp)
target_compile_definitions(spectrast_platform PRIVATE SPECTRAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(spectrast_platform PUBLIC ${PROJECT_SOURCE_DIR})
# platform/ uses raster/ headers only where they do not depend on the tile size, so programs
# choose which build of the rasterizer (spectrast_raster, or a tile-size variant) they link.
target_link_libraries(spectrast_platform PUBLIC Threads::Threads PNG::PNG PkgConfig::LCMS2
                      OpenEXR::OpenEXR SDL2::SDL2
                      spectrast_spectral PRIVATE spectrast_warnings)
