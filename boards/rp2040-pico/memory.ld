/* Raspberry Pi Pico: 2 MiB of QSPI flash mapped at 0x10000000 (execute-in-place), 264 KiB of
   SRAM at 0x20000000 (banks 0-3 striped, then banks 4 and 5: one contiguous range).

   The first 256 bytes of flash are boot2 (boot2.S with its CRC), which the boot ROM runs; boot2
   enters the image through the vector table right after it, at 0x10000100. The stack's size is
   what the build's stack bound (cmake/stack_bound.py) checks the firmware's worst case against. */
MEMORY
{
  BOOT2 (rx) : ORIGIN = 0x10000000, LENGTH = 256
  FLASH (rx) : ORIGIN = 0x10000100, LENGTH = 2048K - 256
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 264K
}
__stack_bytes = 2048;

SECTIONS
{
  .boot2 : { KEEP(*(.boot2)) } > BOOT2
}
ASSERT(SIZEOF(.boot2) == 256, "boot2 must be exactly 256 bytes: 252 of code and its CRC-32")
INCLUDE sections.ld
ASSERT(SIZEOF(.vectors) == (16 + 32) * 4, "the vector table needs the 16 system entries and all 32 IRQ slots (irq_vectors.cpp)")

/* Code that must not run from flash (flash_unique_id.cpp): linked in RAM after .bss, its bytes
   kept in flash after .data's and copied by the code that calls it. */
SECTIONS
{
  .ramfunc : {
    . = ALIGN(4);
    __ramfunc_start = .;
    *(.ramfunc .ramfunc.*)
    . = ALIGN(4);
    __ramfunc_end = .;
  } > RAM AT > FLASH
  __ramfunc_load = LOADADDR(.ramfunc);
}
