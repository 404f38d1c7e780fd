# A consumer of the installed package: find_package(spectrast) and its namespaced targets.
cmake_minimum_required(VERSION 3.25)
project(spectrast_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(spectrast 0.1 REQUIRED)
add_executable(consumer_frame frame.cpp)
target_link_libraries(consumer_frame PRIVATE spectrast::runtime)
