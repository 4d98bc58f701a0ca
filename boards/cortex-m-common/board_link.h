// What every QEMU board provides to the common main loop (cortex-m-common/main.cpp): its link (a
// UART, polled) and its bring-up. The constants that describe a board (name, arena, payload)
// are in the board folder's board.h.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::board {

// Clocks, pins and the link's UART, right after reset.
void init();

// One received byte, if one is waiting.
bool link_read(uint8_t* byte);

// Sends every byte (waits for room in the UART).
void link_write(const uint8_t* bytes, size_t length);

// Waits until a byte may have arrived, or returns at once if the board cannot sleep on its UART.
// QEMU runs the host's side of the UART on the thread the guest competes with for QEMU's big lock
// with every register read, so a board that polls without pause slows its own link down.
void link_wait();

}  // namespace radbake::board
