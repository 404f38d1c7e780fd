# The bare-metal firmware image for QEMU's MPS2 boards (cortex-m3: mps2-an385, cortex-m7:
# mps2-an500). Newlib with librdimon carries stdio over semihosting.

# An MPS2 image: startup.cpp and `main`, linked by mps2.ld with newlib over semihosting.
function(spectrast_mps2_image name main)
  add_executable(${name} startup.cpp ${main})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf"
                        LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -nostartfiles
                      --specs=rdimon.specs -Wl,--gc-sections -Wl,-Map=${name}.map)
  target_link_libraries(${name} PRIVATE spectrast_freestanding spectrast_warnings)
endfunction()

# firmware_mps2: the boards' scene; firmware_mps2_budget: the microcontroller budget's frame.
spectrast_mps2_image(firmware_mps2 main.cpp)
target_link_libraries(firmware_mps2 PRIVATE spectrast_firmware_scene)
spectrast_mps2_image(firmware_mps2_budget main.cpp)
target_link_libraries(firmware_mps2_budget PRIVATE spectrast_firmware_budget)

# The firmware component's image: the animated sequence from the pack linked into flash, with
# the core's own vertex stage (float with an FPU, fixed point without); on a core with an FPU,
# runtime_mps2_fixed runs the fixed-point stage too.
set(SPECTRAST_RUNTIME_STRIP_ROWS "" CACHE STRING
    "Strip height (pixel rows) of the runtime image; empty: the sequence's (sequence_config.h)")
set(SPECTRAST_RUNTIME_CARRY_MESHLETS "" CACHE STRING
    "Carry slots (RuntimeConfig::carry_meshlets) of the runtime image; empty: the default")
set(SPECTRAST_RUNTIME_LOBE_FREE "" CACHE STRING
    "0: the runtime image without lobe-free meshlets (RuntimeConfig::lobe_free_meshlets); empty: on")
set(SPECTRAST_RUNTIME_PROFILE_FRAMES "" CACHE STRING
    "Empty: the whole sequence; N: only its first N frames in strips (bench/mps2_profile.py)")
set(runtime_images runtime_mps2)
if(SPECTRAST_MCU_FLAGS MATCHES "mfpu")
  list(APPEND runtime_images runtime_mps2_fixed)
endif()
foreach(image ${runtime_images})
  spectrast_mps2_image(${image} runtime_main.cpp)
  target_link_libraries(${image} PRIVATE spectrast_sequence)
  if(SPECTRAST_RUNTIME_STRIP_ROWS)
    target_compile_definitions(${image} PRIVATE
                               SPECTRAST_RUNTIME_STRIP_ROWS=${SPECTRAST_RUNTIME_STRIP_ROWS})
  endif()
  if(NOT SPECTRAST_RUNTIME_CARRY_MESHLETS STREQUAL "")
    target_compile_definitions(${image} PRIVATE
                               SPECTRAST_RUNTIME_CARRY_MESHLETS=${SPECTRAST_RUNTIME_CARRY_MESHLETS})
  endif()
  if(NOT SPECTRAST_RUNTIME_LOBE_FREE STREQUAL "")
    target_compile_definitions(${image} PRIVATE
                               SPECTRAST_RUNTIME_LOBE_FREE=${SPECTRAST_RUNTIME_LOBE_FREE})
  endif()
  if(SPECTRAST_RUNTIME_PROFILE_FRAMES)
    target_compile_definitions(${image} PRIVATE
                               SPECTRAST_RUNTIME_PROFILE_FRAMES=${SPECTRAST_RUNTIME_PROFILE_FRAMES})
  endif()
endforeach()
if(TARGET runtime_mps2_fixed)
  target_compile_definitions(runtime_mps2_fixed PRIVATE SPECTRAST_RUNTIME_FIXED_VERTEX)
endif()

# Images of a large scene's sizes (2.5 MB of constants and 3.3 MB of bss: they must boot) and of
# too large ones (past flash, past RAM: they must not link, with ld's message of by how much).
foreach(image memory_fits memory_flash_overflow memory_ram_overflow)
  spectrast_mps2_image(${image}_mps2 memory_main.cpp)
endforeach()
target_compile_definitions(memory_fits_mps2 PRIVATE SPECTRAST_FLASH_BYTES=2500000
                           SPECTRAST_RAM_BYTES=3300000)
target_compile_definitions(memory_flash_overflow_mps2 PRIVATE SPECTRAST_FLASH_BYTES=4300000
                           SPECTRAST_RAM_BYTES=1000)
target_compile_definitions(memory_ram_overflow_mps2 PRIVATE SPECTRAST_FLASH_BYTES=1000
                           SPECTRAST_RAM_BYTES=4200000)
set_target_properties(memory_flash_overflow_mps2 memory_ram_overflow_mps2 PROPERTIES
                      EXCLUDE_FROM_ALL ON)

# Images that fault on purpose: a bus fault and an undefined instruction (run_fault.sh).
foreach(kind bus undefined)
  spectrast_mps2_image(fault_mps2_${kind} fault_main.cpp)
endforeach()
target_compile_definitions(fault_mps2_undefined PRIVATE SPECTRAST_FAULT_UNDEFINED)

if(SPECTRAST_BUILD_TESTS)
  find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
  add_test(NAME firmware_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mps2.sh ${QEMU_SYSTEM_ARM} ${SPECTRAST_MPS2_BOARD}
                   $<TARGET_FILE:firmware_mps2> ${SPECTRAST_HOST_BUILD}/boards/firmware_host)
  set_tests_properties(firmware_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host PROPERTIES
                       LABELS "board;firmware" TIMEOUT 900)
  # The microcontroller budget (docs/performance.md): the same check, and its instruction count.
  add_test(NAME budget_frame_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mps2.sh ${QEMU_SYSTEM_ARM} ${SPECTRAST_MPS2_BOARD}
                   $<TARGET_FILE:firmware_mps2_budget> ${SPECTRAST_HOST_BUILD}/boards/firmware_host_budget)
  set_tests_properties(budget_frame_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host PROPERTIES
                       LABELS "board;firmware" TIMEOUT 900)
  # The firmware component: every frame of the sequence, strips and whole frames, against the
  # host's; its instructions per frame, RAM (the stack measured) and flash.
  # A large scene's image boots; one past flash or RAM fails to link, saying by how much.
  add_test(NAME an_image_of_2_5_MB_code_and_3_3_MB_bss_boots_on_${SPECTRAST_MPS2_BOARD}
           COMMAND ${QEMU_SYSTEM_ARM} -M ${SPECTRAST_MPS2_BOARD} -nographic -monitor none
                   -serial null -semihosting-config enable=on,target=native
                   -kernel $<TARGET_FILE:memory_fits_mps2>)
  set_tests_properties(an_image_of_2_5_MB_code_and_3_3_MB_bss_boots_on_${SPECTRAST_MPS2_BOARD}
                       PROPERTIES LABELS "board;firmware" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "of bss: intact")
  foreach(region flash ram)
    string(TOUPPER ${region} upper)
    add_test(NAME an_image_past_${region}_does_not_link_and_says_by_how_much
             COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target
                     memory_${region}_overflow_mps2)
    set_tests_properties(an_image_past_${region}_does_not_link_and_says_by_how_much PROPERTIES
                         LABELS "firmware" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "region `${upper}' overflowed by [0-9]+ bytes")
  endforeach()
  # A fault is reported with its registers and a failing exit, never a lockup.
  foreach(kind bus undefined)
    add_test(NAME a_${kind}_fault_on_${SPECTRAST_MPS2_BOARD}_is_reported
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fault.sh ${QEMU_SYSTEM_ARM}
                     ${SPECTRAST_MPS2_BOARD} $<TARGET_FILE:fault_mps2_${kind}> ${kind})
    set_tests_properties(a_${kind}_fault_on_${SPECTRAST_MPS2_BOARD}_is_reported PROPERTIES
                         LABELS "board;firmware" TIMEOUT 120)
  endforeach()
  # (Against the host's frames from the same vertex stage.)
  foreach(image ${runtime_images})
    if(image STREQUAL runtime_mps2_fixed OR NOT SPECTRAST_MCU_FLAGS MATCHES "mfpu")
      set(stage fixed)
    else()
      set(stage float)
    endif()
    add_test(NAME ${image}_sequence_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mps2.sh ${QEMU_SYSTEM_ARM} ${SPECTRAST_MPS2_BOARD}
                     $<TARGET_FILE:${image}> ${SPECTRAST_HOST_BUILD}/boards/runtime_sequence
                     ${SPECTRAST_GENERATED}/mcu_sequence.spak strips 32 ${stage})
    set_tests_properties(${image}_sequence_on_${SPECTRAST_MPS2_BOARD}_hashes_like_the_host
                         PROPERTIES LABELS "board;firmware" TIMEOUT 1200)
  endforeach()
endif()
