# Cortex-M7 with clang (Debian's clang, its Arm back end) instead of arm-none-eabi-gcc: for
# projects whose firmware is built with clang and that take spectrast's freestanding libraries as
# a subproject (tests/subproject). clang brings no C++ library for bare metal, so the headers
# (newlib and libstdc++ for this core's multilib) are arm-none-eabi-g++'s, asked from it.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER clang)
set(CMAKE_CXX_COMPILER clang++)
set(CMAKE_C_COMPILER_TARGET arm-none-eabi)
set(CMAKE_CXX_COMPILER_TARGET arm-none-eabi)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(mcu_flags -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
execute_process(COMMAND arm-none-eabi-g++ ${mcu_flags} -E -x c++ - -v INPUT_FILE /dev/null
                ERROR_VARIABLE gcc_search OUTPUT_QUIET RESULT_VARIABLE gcc_failed)
if(gcc_failed)
  message(FATAL_ERROR "clang-cortex-m7.cmake takes its C++ headers from arm-none-eabi-g++, "
                      "which did not run (scripts/bootstrap.sh --all installs it)")
endif()
string(REGEX MATCH "#include <...> search starts here:\n(.*)End of search list" _ "${gcc_search}")
string(REGEX REPLACE "\n" ";" gcc_dirs "${CMAKE_MATCH_1}")
list(JOIN mcu_flags " " flags)
foreach(dir ${gcc_dirs})
  string(STRIP "${dir}" dir)
  # gcc's own intrinsic headers stay out: clang has its own (stdint, arm_acle).
  if(dir AND NOT dir MATCHES "/lib/gcc/arm-none-eabi/[^/]+/include")
    string(APPEND flags " -isystem ${dir}")
  endif()
endforeach()
set(CMAKE_C_FLAGS_INIT "${flags}")
set(CMAKE_CXX_FLAGS_INIT "${flags}")
