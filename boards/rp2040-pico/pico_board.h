// What the Pico's drivers give its main (main.cpp): bring-up and the board's identity. The USB
// controller's driver is the chip's (firmware/usb/portable/raspberrypi/rp2040); the constants that
// describe the board are in board.h.
#pragma once

#include <stdint.h>

namespace radbake::board {

// The 12 MHz crystal through PLL_SYS to clk_sys (125 MHz) and through PLL_USB to clk_usb
// (48 MHz); then the USB controller taken out of reset.
void clocks_init();

// The flash chip's 64-bit unique id (command 4Bh), read once at start-up: the serial number.
// The RP2040 itself has no per-chip id (its CHIP_ID register names the part and revision only).
inline constexpr uint8_t kUniqueIdBytes = 8;
void read_flash_unique_id(uint8_t (&id)[kUniqueIdBytes]);

// 32 bits from the ring oscillator's random bit: a session id that differs on every boot.
uint32_t random_word();

}  // namespace radbake::board
