# Firmware scenes: each bakes a scene file into integer tables at build time (host builds; cross
# and bare-metal builds compile the host's baked source) with render_frame(), which every image
# links: the host's, the Linux boards', the MPS2 images.
#   spectrast_firmware_scene   SPECTRAST_FIRMWARE_SCENE (the boards' frame)
#   spectrast_firmware_budget  scenes/bench/mcu-20k.json: the microcontroller budget's frame
#                              (20k triangles, 320x240, per-pixel Blinn, baked, fixed point in
#                              the microcontroller tier: spectral/fixed/mcu_kernels.h)
set(SPECTRAST_FIRMWARE_SCENE ${PROJECT_SOURCE_DIR}/scenes/boards/tcs-metals-suns.json CACHE FILEPATH
    "Scene baked into the firmware images")
set(SPECTRAST_FIRMWARE_SIZE 160 120 CACHE STRING "Firmware frame width and height")

# NUMERIC: fixed (the exact tier) or fixed-mcu.
function(spectrast_add_firmware_scene target scene generated width height numeric)
  set(scene_cpp ${SPECTRAST_GENERATED}/${generated})
  if(SPECTRAST_HOST_TOOLS)
    add_custom_command(
      OUTPUT ${scene_cpp}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${SPECTRAST_GENERATED}
      COMMAND bake_firmware_scene ${scene} ${scene_cpp} ${width} ${height} ${numeric}
      DEPENDS bake_firmware_scene ${scene}
      COMMENT "Baking ${scene} into firmware"
      VERBATIM)
  endif()
  add_library(${target} STATIC ${scene_cpp} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/render_frame.cpp)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  # The tile buffers are sized for the scene's samples per pixel ("image": {"samples": N}, 1 when
  # absent); render_frame refuses a scene that needs more.
  file(READ ${scene} scene_json)
  string(JSON samples ERROR_VARIABLE no_samples GET "${scene_json}" image samples)
  if(no_samples)
    set(samples 1)
  endif()
  target_compile_definitions(${target} PRIVATE SPECTRAST_FIRMWARE_SAMPLES=${samples})
  target_link_libraries(${target} PUBLIC spectrast_raster PRIVATE spectrast_freestanding)
  if(SPECTRAST_BARE_METAL)
    target_compile_options(${target} PRIVATE -ffunction-sections -fdata-sections)
  endif()
  spectrast_bare_metal_tuning(${target} frame)  # cmake/bare_metal_tuning.cmake
endfunction()

spectrast_add_firmware_scene(spectrast_firmware_scene ${SPECTRAST_FIRMWARE_SCENE}
                             firmware_scene.cpp ${SPECTRAST_FIRMWARE_SIZE} fixed)
spectrast_add_firmware_scene(spectrast_firmware_budget ${PROJECT_SOURCE_DIR}/scenes/bench/mcu-20k.json
                             firmware_budget.cpp 320 240 fixed-mcu)

# The firmware component's sequence (sequence.h): its scene packed at build time
# (tools/pack_assets), as a file for programs that load it and as C++ for images that link it
# into flash; cross and bare-metal builds take the host's.
set(SPECTRAST_SEQUENCE_SCENE ${PROJECT_SOURCE_DIR}/scenes/mcu-sequence.json CACHE FILEPATH
    "Scene packed for the firmware component's sequence")
set(sequence_pack ${SPECTRAST_GENERATED}/mcu_sequence.spak)
set(sequence_pack_cpp ${SPECTRAST_GENERATED}/mcu_sequence_pack.cpp)
if(SPECTRAST_HOST_TOOLS)
  add_custom_command(
    OUTPUT ${sequence_pack} ${sequence_pack_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPECTRAST_GENERATED}
    COMMAND pack_assets ${SPECTRAST_SEQUENCE_SCENE} ${sequence_pack} --spectra --cpp ${sequence_pack_cpp}
            kSequencePack
    DEPENDS pack_assets ${SPECTRAST_SEQUENCE_SCENE}
    COMMENT "Packing ${SPECTRAST_SEQUENCE_SCENE} for the firmware component"
    VERBATIM)
  add_custom_target(spectrast_sequence_pack ALL DEPENDS ${sequence_pack} ${sequence_pack_cpp})
endif()
add_library(spectrast_sequence STATIC ${CMAKE_CURRENT_LIST_DIR}/sequence.cpp ${sequence_pack_cpp})
target_include_directories(spectrast_sequence PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_sequence PUBLIC spectrast_runtime
                      PRIVATE spectrast_warnings spectrast_freestanding)
if(SPECTRAST_BARE_METAL)
  target_compile_options(spectrast_sequence PRIVATE -ffunction-sections -fdata-sections)
endif()
