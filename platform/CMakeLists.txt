# platform/: everything that touches the OS (threads, files, devices).
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)

add_library(spectrast_platform STATIC thread_pool.cpp png_writer.cpp atomic_file.cpp)
target_include_directories(spectrast_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_platform PUBLIC spectrast_raster Threads::Threads PNG::PNG
                      PRIVATE spectrast_warnings)
