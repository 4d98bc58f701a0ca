/* boot2 runs where the boot ROM copies it: the last 256 bytes of SRAM5 (datasheet 2.8.1). The
   code must leave the last 4 of them for the CRC (cmake/rp2040_boot2.py adds it). */
MEMORY
{
  BOOT2 (rx) : ORIGIN = 0x20041F00, LENGTH = 252
}
SECTIONS
{
  .boot2 : { KEEP(*(.text.boot2)) } > BOOT2
}
