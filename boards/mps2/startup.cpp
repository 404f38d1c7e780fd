// Reset and fault entry for the MPS2 images: the vector table, .data copied from flash, .bss
// zeroed, the FPU enabled on the Cortex-M7, static constructors, then main(). A fault prints its
// name, the stacked registers and the fault status and address registers over semihosting and
// stops QEMU with a failing status instead of hanging.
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

// What a fault reports: its name, the registers the core stacked on entry (r0-r3, r12, lr, pc,
// xPSR: ARMv7-M Architecture Reference Manual B1.5.6) from the stack EXC_RETURN names, the stack
// pointer before entry, and the System Control Block's fault status and address registers
// (B3.2.15-B3.2.18): CFSR's MMARVALID (bit 7) and BFARVALID (bit 15) say whether MMFAR and BFAR
// hold the faulting address.
namespace {

constexpr const char* kFaultNames[] = {"NMI",      "HardFault",  "MemManage fault",
                                       "BusFault", "UsageFault", "unexpected exception"};

void put_hex(char*& out, const char* label, uint32_t v) {
  while (*label != '\0') *out++ = *label++;
  *out++ = '0', *out++ = 'x';
  for (int shift = 28; shift >= 0; shift -= 4) *out++ = "0123456789abcdef"[(v >> shift) & 15];
}

uint32_t scb(uint32_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

}  // namespace

[[noreturn]] void report_fault(const uint32_t* frame, uint32_t exc_return, uint32_t kind) {
  char text[400], *out = text;
  const char* prefix = "mps2: ";
  while (*prefix != '\0') *out++ = *prefix++;
  for (const char* n = kFaultNames[kind < 6 ? kind : 5]; *n != '\0';) *out++ = *n++;
  const uint32_t cfsr = scb(0xE000ED28), hfsr = scb(0xE000ED2C);
  put_hex(out, "\n  pc ", frame[6]);
  put_hex(out, "  lr ", frame[5]);
  put_hex(out, "  xpsr ", frame[7]);
  put_hex(out, "  sp ", uint32_t(reinterpret_cast<uintptr_t>(frame + 8)));
  put_hex(out, "\n  r0 ", frame[0]);
  put_hex(out, "  r1 ", frame[1]);
  put_hex(out, "  r2 ", frame[2]);
  put_hex(out, "  r3 ", frame[3]);
  put_hex(out, "  r12 ", frame[4]);
  put_hex(out, "\n  cfsr ", cfsr);
  put_hex(out, "  hfsr ", hfsr);
  put_hex(out, "  exc_return ", exc_return);
  if (cfsr & (1u << 7)) put_hex(out, "\n  faulting data address (mmfar) ", scb(0xE000ED34));
  if (cfsr & (1u << 15)) put_hex(out, "\n  faulting bus address (bfar) ", scb(0xE000ED38));
  *out++ = '\n';
  *out = '\0';
  spectrast::mps2::semihosting_write0(text);
  spectrast::mps2::semihosting_exit_failure();
}

// A stack of its own for report_fault: the fault may be the main stack's overflow.
alignas(8) uint32_t spectrast_fault_stack[256];

// Each handler passes the stacked frame (main or process stack, EXC_RETURN bit 2), EXC_RETURN and
// its kind to report_fault on the fault stack.
#define SPECTRAST_FAULT_HANDLER(name, kind)       \
  [[gnu::naked, noreturn]] void name() {          \
    __asm volatile(                               \
        "tst lr, #4\n"                            \
        "ite eq\n"                                \
        "mrseq r0, msp\n"                         \
        "mrsne r0, psp\n"                         \
        "mov r1, lr\n"                            \
        "movs r2, #" #kind                        \
        "\n"                                      \
        "ldr r3, =spectrast_fault_stack + 1024\n" \
        "mov sp, r3\n"                            \
        "b report_fault\n");                      \
  }
SPECTRAST_FAULT_HANDLER(NMI_Handler, 0)
SPECTRAST_FAULT_HANDLER(HardFault_Handler, 1)
SPECTRAST_FAULT_HANDLER(MemManage_Handler, 2)
SPECTRAST_FAULT_HANDLER(BusFault_Handler, 3)
SPECTRAST_FAULT_HANDLER(UsageFault_Handler, 4)
SPECTRAST_FAULT_HANDLER(Unexpected_Handler, 5)
#undef SPECTRAST_FAULT_HANDLER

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
