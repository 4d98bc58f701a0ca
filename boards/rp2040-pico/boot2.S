/* Boot stage 2 (RP2040 datasheet 2.8.1): the 252 bytes of code the boot ROM copies from the start
   of flash to SRAM (0x20041F00), checks against the CRC-32 in the next 4 bytes and runs. It sets
   the flash interface (the SSI) up for execute-in-place with the plainest read any SPI flash
   knows, 03h (serial, 24-bit address, no dummy cycles): slower than the Pico's W25Q080 could
   go, but what the image needs (it runs from flash only at start-up and between frames) and
   correct for every 25-series part a board might carry. Then it enters the image through its
   vector table right after boot2 (0x10000100), as the ROM expects.

   Called by the ROM with lr = 0; any other caller (a debugger re-running it) gets a return. */
    .syntax unified
    .cpu cortex-m0plus
    .thumb

    .equ XIP_SSI_BASE, 0x18000000
    .equ SSI_CTRLR0, 0x00
    .equ SSI_CTRLR1, 0x04
    .equ SSI_SSIENR, 0x08
    .equ SSI_BAUDR, 0x14
    .equ SSI_SPI_CTRLR0, 0xF4
    /* SSI clock = clk_sys / 4: at most 31.25 MHz once clk_sys is 125 MHz, under the 03h read's 50 MHz. */
    .equ CLKDIV, 4
    /* CTRLR0: standard SPI frames (SPI_FRF 0), 32-bit data frames (DFS_32 = 31), EEPROM-read
       transfer mode (TMOD 3: send instruction and address, then only receive). */
    .equ CTRLR0_XIP, (31 << 16) | (3 << 8)
    /* SPI_CTRLR0: XIP instruction 03h, 8-bit instruction (INST_L 2), 24-bit address (ADDR_L 6),
       instruction and address both on one line (TRANS_TYPE 0), no wait cycles. */
    .equ SPI_CTRLR0_XIP, (0x03 << 24) | (2 << 8) | (6 << 2)
    .equ IMAGE_VECTORS, 0x10000100
    .equ M0PLUS_VTOR, 0xE000ED08

    .section .text.boot2, "ax"
    .global radbake_boot2
    .type radbake_boot2, %function
radbake_boot2:
    push {lr}
    ldr r3, =XIP_SSI_BASE
    movs r1, #0                    /* the SSI takes configuration only while disabled */
    str r1, [r3, #SSI_SSIENR]
    movs r1, #CLKDIV
    str r1, [r3, #SSI_BAUDR]
    ldr r1, =CTRLR0_XIP
    str r1, [r3, #SSI_CTRLR0]
    ldr r1, =SPI_CTRLR0_XIP
    ldr r0, =(XIP_SSI_BASE + SSI_SPI_CTRLR0)  /* beyond the 5-bit immediate offset of str */
    str r1, [r0]
    movs r1, #0                    /* NDF 0: each XIP access reads one 32-bit frame */
    str r1, [r3, #SSI_CTRLR1]
    movs r1, #1
    str r1, [r3, #SSI_SSIENR]

    pop {r0}
    cmp r0, #0
    beq enter_image
    bx r0
enter_image:
    ldr r0, =IMAGE_VECTORS
    ldr r1, =M0PLUS_VTOR
    str r0, [r1]
    ldmia r0!, {r1, r2}            /* initial stack pointer, reset handler */
    msr msp, r1
    bx r2

    .ltorg
