/* LM3S6965: 256 KiB of flash at 0, 64 KiB of SRAM at 0x20000000. The stack's size is what the
   build's stack bound (cmake/stack_bound.py) checks the firmware's worst case against. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 64K
}
__stack_bytes = 2048;
INCLUDE sections.ld
