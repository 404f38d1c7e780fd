# Linux on ARM with Debian's cross compiler, for the toolchain files that set SPECTRAST_TRIPLE,
# SPECTRAST_PROCESSOR and SPECTRAST_QEMU_USER_NAME and include this. CTest runs the programs on
# the build machine under qemu-user against Debian's multiarch libraries for the triple (libc6,
# libstdc++6, liblcms2, libgpiod in /usr/lib/<triple>, which scripts/bootstrap.sh installs).
# Board images link statically (boards/CMakeLists.txt).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${SPECTRAST_PROCESSOR})
set(CMAKE_C_COMPILER ${SPECTRAST_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SPECTRAST_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${SPECTRAST_TRIPLE})
find_program(SPECTRAST_QEMU_USER ${SPECTRAST_QEMU_USER_NAME} REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${SPECTRAST_QEMU_USER})
# GCC 12's -Wrestrict misfires on std::string code inlined from libstdc++ (GCC bug 105651, fixed
# in GCC 13); on armhf it is an error under -Werror, over libstdc++'s own code.
set(CMAKE_CXX_FLAGS_INIT "-Wno-restrict")
