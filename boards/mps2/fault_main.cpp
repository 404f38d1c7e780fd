// An image that faults on purpose, for the test that a fault is reported, not a lockup: a load
// from an address no device answers (a BusFault, escalated to HardFault) or an undefined
// instruction (a UsageFault, escalated to HardFault), chosen at build time.
#include <cstdint>
#include <cstdio>

int main() {
  std::printf("fault image: about to fault\n");
  std::fflush(stdout);
#ifdef SPECTRAST_FAULT_UNDEFINED
  __builtin_trap();
#else
  const uint32_t v = *reinterpret_cast<volatile uint32_t*>(0x50000000u);
  std::printf("read %08x: no fault\n", unsigned(v));
#endif
  return 0;
}
