# Cortex-M7 with its double-precision FPU: QEMU's mps2-an500.
set(SPECTRAST_MCU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(SPECTRAST_MPS2_BOARD mps2-an500)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
