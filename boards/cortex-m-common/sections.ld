/* The sections of every Cortex-M image; each board's linker script defines the FLASH and RAM
   regions and __stack_bytes, then includes this file.

   RAM, from its start: the boot parameters (written by the host's launcher before reset, never
   zeroed), the stack (growing down towards them, so an overflow leaves RAM and faults instead of
   silently corrupting the arena), then data and bss. A board whose buffers, arena and stack do
   not fit its RAM fails to link. */
ENTRY(radbake_reset)

SECTIONS
{
  /* The core's 16 entries (startup.cpp), then a board's interrupt slots if it has them (the Pico's
     irq_vectors.cpp). */
  .vectors : { KEEP(*(.vectors)) KEEP(*(.vectors.irq)) } > FLASH
  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(.init_array .init_array.*))
    __init_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > FLASH

  .boot_parameters (NOLOAD) : { KEEP(*(.boot_parameters)) } > RAM
  ASSERT(ADDR(.boot_parameters) == ORIGIN(RAM), "the boot parameters must sit at the start of RAM, where the launcher writes them")
  .stack (NOLOAD) : {
    . = ALIGN(8);
    __stack_limit = .;
    . += __stack_bytes;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM
  .data : {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM
}
