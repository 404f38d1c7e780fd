/* QEMU's MPS2 boards (AN385 Cortex-M3, AN500 Cortex-M7): code and constants in ZBT SSRAM1 at
   0x00000000 (the vector table first: the core reads its stack pointer and reset address there),
   data, bss, heap and stack in SSRAM2/3 at 0x20000000. 4 MiB each. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(Reset_Handler)
STACK_BYTES = 64K;

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    KEEP(*(.init)) KEEP(*(.fini))
    *(.rodata*)
    . = ALIGN(4);
    __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
    __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
    __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  __data_load = LOADADDR(.data);
  .data : ALIGN(8) { __data_start = .; *(.data*) . = ALIGN(8); __data_end = .; } > RAM AT > FLASH
  /* bss and the stack are placed in RAM only (their load address is their address): in the
     data's segment, loaded at its flash address, QEMU's loader zero-filled the bss's size from
     there, past the end of SSRAM1 into its mirror at 4 MiB and so over the vector table and
     code when code and bss together passed 4 MiB (a lockup at PC 0). */
  .bss (NOLOAD) : ALIGN(8) { __bss_start = .; *(.bss*) *(COMMON) . = ALIGN(8); __bss_end = .; } > RAM AT > RAM
  end = .;  /* newlib's heap (sbrk) starts here; the frame loop does not use it */
  /* The stack's room, reserved so that ld says by how many bytes RAM overflows. */
  .stack (NOLOAD) : ALIGN(8) { . = . + STACK_BYTES; } > RAM AT > RAM
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack_top - STACK_BYTES;
  ASSERT(__bss_end <= __stack_limit, "data and bss overlap the stack: the scene is too large for RAM")
}
