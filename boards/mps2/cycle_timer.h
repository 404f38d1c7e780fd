// Counting instructions on QEMU's MPS2 boards. Under `-icount shift=0` every guest instruction
// advances virtual time by 1 ns, and the CMSDK APB timer (TIMER0 at 0x40000000, counting down at
// the board's peripheral clock) runs on virtual time, so timer ticks are instructions times a
// fixed ratio. calibrate() measures that ratio on a loop of known length, so no clock frequency
// is assumed.
#pragma once

#include <cstdint>

namespace spectrast::mps2 {

class CycleTimer {
 public:
  void start() {
    reg(kCtrl) = 0;
    reg(kReload) = 0xFFFFFFFFu;
    reg(kValue) = 0xFFFFFFFFu;
    reg(kCtrl) = 1;  // enable, no interrupt
  }
  uint32_t ticks() const { return 0xFFFFFFFFu - reg(kValue); }  // since start(), < 2^32

  // Ticks taken by `iterations` passes of a two-instruction loop (subs, bne).
  uint32_t ticks_for_loop(uint32_t iterations) {
    const uint32_t before = ticks();
    uint32_t n = iterations;
    __asm volatile(
        "1: subs %0, %0, #1\n"
        "   bne 1b\n"
        : "+r"(n)
        :
        : "cc");
    return ticks() - before;
  }

 private:
  static constexpr uintptr_t kBase = 0x40000000;
  static constexpr uintptr_t kCtrl = 0x0, kValue = 0x4, kReload = 0x8;
  static volatile uint32_t& reg(uintptr_t offset) {
    return *reinterpret_cast<volatile uint32_t*>(kBase + offset);
  }
};

}  // namespace spectrast::mps2
