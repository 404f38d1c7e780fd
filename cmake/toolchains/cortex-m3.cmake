# Cortex-M3, no FPU: QEMU's mps2-an385.
set(SPECTRAST_MCU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(SPECTRAST_MPS2_BOARD mps2-an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
