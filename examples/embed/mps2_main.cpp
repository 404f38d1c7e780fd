// The example on a Cortex-M board (QEMU's MPS2 AN500, Cortex-M7; AN385, Cortex-M3): its own
// vector table and reset handler, output and exit over Arm semihosting (ARM DUI 0471: SYS_WRITE0
// 0x04, SYS_EXIT 0x18). No C library start-up: only memcpy and memset come from newlib.
#include <cstdint>

#include "app.h"

extern const uint8_t kExamplePack[];
extern const uint32_t kExamplePack_bytes;

extern "C" {
extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
[[noreturn]] void example_reset();  // mps2.ld's entry
}

namespace {

uint32_t semihosting(uint32_t op, const void* arg) {
  register uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
void print(const char* s) {
  semihosting(0x04, s);
}
[[noreturn]] void exit_with(int status) {
  // ADP_Stopped_ApplicationExit (0x20026) exits QEMU with 0; RunTimeErrorUnknown (0x20023) with 1.
  semihosting(0x18, reinterpret_cast<const void*>(status == 0 ? 0x20026 : 0x20023));
  for (;;) {
  }
}

}  // namespace

[[noreturn]] void example_reset() {
  for (uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
#if defined(__ARM_FP)
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88) |= 0xFu << 20;  // CPACR: the FPU on
  __asm volatile("dsb\n isb" ::: "memory");
#endif
  exit_with(example::run_app(kExamplePack, kExamplePack_bytes, 8, print));
}

namespace {

[[noreturn]] void fault() {
  print("example: fault\n");
  exit_with(1);
}

using Handler = void (*)();
[[gnu::section(".vectors"), gnu::used]] const Handler kVectors[16] = {
    reinterpret_cast<Handler>(__stack_top),
    example_reset,
    fault,
    fault,
    fault,
    fault,
    fault,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    fault,
    fault,
    nullptr,
    fault,
    fault};

}  // namespace
