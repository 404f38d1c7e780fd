// Reset and fault entry for the MPS2 images: the vector table, .data copied from flash, .bss
// zeroed, the FPU enabled on the Cortex-M7, static constructors, then main(). A fault prints its
// name over semihosting and stops QEMU with a failing status instead of hanging.
#include <cstdint>
#include <cstdlib>

#include "boards/mps2/semihosting.h"

extern "C" {
extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
void __libc_init_array();
void initialise_monitor_handles();
int main();

// -nostartfiles leaves out crti/crtn, whose _init and _fini newlib's init/fini arrays call; the
// constructors themselves come from .init_array.
void _init() {}
void _fini() {}

[[noreturn]] void Reset_Handler() {
  for (uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
#if defined(__ARM_FP)
  // CPACR: full access to CP10 and CP11 (the FPU) before any floating-point instruction.
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88) |= 0xFu << 20;
  __asm volatile("dsb\n isb" ::: "memory");
#endif
  initialise_monitor_handles();
  __libc_init_array();
  std::exit(main());
}

[[noreturn]] static void fault(const char* name) {
  spectrast::mps2::semihosting_write0(name);
  spectrast::mps2::semihosting_exit_failure();
}
[[noreturn]] void NMI_Handler() {
  fault("mps2: NMI\n");
}
[[noreturn]] void HardFault_Handler() {
  fault("mps2: HardFault\n");
}
[[noreturn]] void MemManage_Handler() {
  fault("mps2: MemManage fault\n");
}
[[noreturn]] void BusFault_Handler() {
  fault("mps2: BusFault\n");
}
[[noreturn]] void UsageFault_Handler() {
  fault("mps2: UsageFault\n");
}
[[noreturn]] void Unexpected_Handler() {
  fault("mps2: unexpected exception\n");
}

using Handler = void (*)();
__attribute__((section(".vectors"), used)) const Handler g_vectors[16] = {
    reinterpret_cast<Handler>(__stack_top),
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Unexpected_Handler,  // SVCall
    Unexpected_Handler,  // DebugMonitor
    nullptr,
    Unexpected_Handler,  // PendSV
    Unexpected_Handler,  // SysTick
};
}
