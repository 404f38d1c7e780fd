# Code-generation flags for the bare-metal builds, in one place. Each was measured with GCC 12.2
# (Debian 12's arm-none-eabi-gcc) on the Cortex-M7 images under qemu-system-arm -icount shift=0,
# and is kept only where taking it out costs at least half a percent of one of these frames
# without costing half a percent on another:
#
#   frame (image)                                  | measured with
#   -----------------------------------------------+--------------------------------------------
#   the firmware component's sequence, max of 36    | runtime_mps2 (ctest -R runtime_mps2 -V)
#   the microcontroller budget frame               | firmware_mps2_budget
#   the boards' frame (the default scene)           | firmware_mps2
#
# Other compilers and GCC versions keep their defaults: the flags work around choices of GCC 12's
# optimisers, which another version may not make.
#
# The frame code (the firmware component, the baked firmware scenes):
#   -fno-tree-pre        partial redundancy elimination hoists the pixel loop's constants and
#                        the vertex loads out of the kernels and spills them back: sequence
#                        -1.25%, budget frame -1.2%
#   -fno-tree-vrp        the value-range pass turns the kernels' sign tests into branches:
#                        budget frame -6.5%, sequence -0.7%
#   -frename-registers   register renaming after allocation: boards' frame -2.2% (-0.4% on the
#                        other two)
# The rasterizer (raster/):
#   -funroll-loops -fno-tree-pre   budget frame -0.57% together (each alone less); no change on
#                        the sequence or the boards' frame
# Measured and not kept: -fira-region=one (+0.9% on the sequence, -0.1% on the budget frame);
# -funroll-loops on the firmware scene's frame loop (+0.2% on the boards' frame).
function(spectrast_bare_metal_tuning target kind)
  if(NOT (SPECTRAST_BARE_METAL AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
          CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12 AND
          CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13))
    return()
  endif()
  if(kind STREQUAL "frame")
    target_compile_options(${target} PRIVATE -fno-tree-pre -fno-tree-vrp -frename-registers)
  elseif(kind STREQUAL "raster")
    target_compile_options(${target} PRIVATE -funroll-loops -fno-tree-pre)
  else()
    message(FATAL_ERROR "spectrast_bare_metal_tuning: kind is frame or raster, not ${kind}")
  endif()
endfunction()
