# The bare-metal firmware image for QEMU's MPS2 boards (cortex-m3: mps2-an385, cortex-m7:
# mps2-an500). Newlib with librdimon carries stdio over semihosting.

add_executable(firmware_mps2 startup.cpp main.cpp)
set_target_properties(firmware_mps2 PROPERTIES SUFFIX ".elf")
target_link_libraries(firmware_mps2 PRIVATE spectrast_firmware_scene spectrast_freestanding
                      spectrast_warnings)
target_link_options(firmware_mps2 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -nostartfiles
                    --specs=rdimon.specs -Wl,--gc-sections -Wl,-Map=firmware_mps2.map)
target_compile_options(spectrast_firmware_scene PRIVATE -ffunction-sections -fdata-sections)
set_target_properties(firmware_mps2 PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)

if(SPECTRAST_BUILD_TESTS)
  find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
  add_test(NAME firmware_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mps2.sh ${QEMU_SYSTEM_ARM} ${SPECTRAST_MPS2_BOARD}
                   $<TARGET_FILE:firmware_mps2> ${SPECTRAST_HOST_BUILD}/boards/firmware_host)
  set_tests_properties(firmware_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host PROPERTIES
                       LABELS "board;firmware" TIMEOUT 900)
endif()
