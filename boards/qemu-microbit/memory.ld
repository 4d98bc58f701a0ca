/* nRF51822 (micro:bit v1): 256 KiB of flash at 0, 16 KiB of RAM at 0x20000000. The stack's size
   is what the build's stack bound (cmake/stack_bound.py) checks the firmware's worst case against. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
__stack_bytes = 1536;
INCLUDE sections.ld
