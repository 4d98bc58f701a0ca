// The Cortex-M0 QEMU board: a BBC micro:bit's nRF51822 (qemu-system-arm -M microbit): 256 KiB
// of flash, 16 KiB of RAM, the link on its UART. A v6-M core: no long multiply (64-bit products
// are libgcc calls, integer-only), no divide instruction.
//
// Its 16 KiB are the emulator's 16k profile: the same arena and payload, so the two boards take
// the same modes for the same scene; all but tiny scenes stream their form factors.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "version.h"  // the firmware version every board reports

namespace radbake::board {

inline constexpr const char* kTargetName = "qemu-microbit";

// 16 KiB of RAM: 12 KiB of arena, three frame buffers of about 530 bytes, the session, the
// stack (linker script) and the boot parameters.
inline constexpr size_t kArenaBytes = 12 * 1024;
// The window (HELLO_REPLY): QEMU's UART chardev hands the guest a byte only when the UART can take
// it, so requests in flight wait in QEMU, never overrun, and the answers are written as they are
// made: the window costs this board no RAM (the same on its 16 KiB). Eight runs in flight
// keep the UART busy through a round trip (scripts/bench-window measures it).
inline constexpr uint8_t kWindow = 8;
inline constexpr uint16_t kMaxPayload = 512;

}  // namespace radbake::board
