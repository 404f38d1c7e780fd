# Linux on arm with Debian's cross compiler (arm-linux-gnueabihf-g++). CTest runs the
# programs on the build machine under qemu-arm-static against Debian's multiarch arm-linux-gnueabihf
# libraries (libc6, libstdc++6, liblcms2, libgpiod from /usr/lib/arm-linux-gnueabihf, which
# scripts/bootstrap.sh installs). Board images link statically (boards/CMakeLists.txt).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)
find_program(SPECTRAST_QEMU_USER qemu-arm-static REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${SPECTRAST_QEMU_USER})
# GCC 12's -Wrestrict misfires on std::string concatenation inlined for 32-bit targets (GCC bug
# 105651, fixed in GCC 13); with -Werror it would stop the build over libstdc++'s own code.
set(CMAKE_CXX_FLAGS_INIT "-Wno-restrict")
