// The two Arm semihosting calls the fault path needs without newlib (ARM DUI 0471, "Semihosting
// operations"): SYS_WRITE0 (0x04) prints a string, SYS_EXIT (0x18) stops the debugger, here QEMU.
// Normal output goes through newlib's stdio, which librdimon routes over the same interface.
#pragma once

#include <cstdint>

namespace spectrast::mps2 {

inline uint32_t semihosting_call(uint32_t op, const void* arg) {
  register uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void semihosting_write0(const char* text) {
  semihosting_call(0x04, text);
}

// ADP_Stopped_RunTimeErrorUnknown: QEMU exits with status 1.
[[noreturn]] inline void semihosting_exit_failure() {
  semihosting_call(0x18, reinterpret_cast<const void*>(0x20023));
  for (;;) {
  }
}

}  // namespace spectrast::mps2
