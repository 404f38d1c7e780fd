# armhf Linux (arm-linux-gnueabihf-g++), tests under qemu-arm-static.
set(SPECTRAST_TRIPLE arm-linux-gnueabihf)
set(SPECTRAST_PROCESSOR arm)
set(SPECTRAST_QEMU_USER_NAME qemu-arm-static)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
