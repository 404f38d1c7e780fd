# aarch64 Linux (aarch64-linux-gnu-g++), tests under qemu-aarch64-static.
set(SPECTRAST_TRIPLE aarch64-linux-gnu)
set(SPECTRAST_PROCESSOR aarch64)
set(SPECTRAST_QEMU_USER_NAME qemu-aarch64-static)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
