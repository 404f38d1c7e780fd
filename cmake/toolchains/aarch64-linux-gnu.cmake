# Linux on aarch64 with Debian's cross compiler (aarch64-linux-gnu-g++). CTest runs the
# programs on the build machine under qemu-aarch64-static against Debian's multiarch aarch64-linux-gnu
# libraries (libc6, libstdc++6, liblcms2, libgpiod from /usr/lib/aarch64-linux-gnu, which
# scripts/bootstrap.sh installs). Board images link statically (boards/CMakeLists.txt).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
find_program(SPECTRAST_QEMU_USER qemu-aarch64-static REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${SPECTRAST_QEMU_USER})
