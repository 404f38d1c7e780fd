# Bare-metal Cortex-M with Debian's arm-none-eabi GCC and newlib, for the toolchain files that set
# SPECTRAST_MCU_FLAGS and SPECTRAST_MPS2_BOARD (the QEMU board, boards/mps2/) and include this.
# Output goes over Arm semihosting (librdimon).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_C_FLAGS_INIT "${SPECTRAST_MCU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${SPECTRAST_MCU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${SPECTRAST_MCU_FLAGS}")
