// The Cortex-M3 QEMU board: a Stellaris LM3S6965 (qemu-system-arm -M lm3s6965evb): 256 KiB of
// flash, 64 KiB of SRAM, the link on UART0 (a PL011).
//
// Chosen over mps2-an385 (CMSDK UART) for its link: echoing through a QEMU TCP chardev, the PL011
// moved 10-15 KiB/s and the CMSDK UART 2-8 KiB/s (scripts/bench-qemu measures the chosen one).
// Its 64 KiB are the emulator's 64k profile: the same arena and payload, so the two boards take
// the same modes for the same scene.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "version.h"  // the firmware version every board reports

namespace radbake::board {

inline constexpr const char* kTargetName = "qemu-m3";

// 64 KiB of RAM: 56 KiB of arena, three frame buffers of about 1 KiB, the session, the stack
// (linker script) and the boot parameters.
inline constexpr size_t kArenaBytes = 56 * 1024;
// The window (HELLO_REPLY): QEMU's UART chardev hands the guest a byte only when the UART can take
// it, so requests in flight wait in QEMU, never overrun, and the answers are written as they are
// made: the window costs this board no RAM (the same on its 64 KiB). Eight runs in flight
// keep the UART busy through a round trip (scripts/bench-window measures it).
inline constexpr uint8_t kWindow = 8;
inline constexpr uint16_t kMaxPayload = 1024;

}  // namespace radbake::board
