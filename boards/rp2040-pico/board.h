// The Raspberry Pi Pico: an RP2040 (two Cortex-M0+ cores, this image uses one), 264 KiB of SRAM,
// 2 MiB of QSPI flash (a W25Q080), the host link over the RP2040's full-speed USB controller:
// the vendor (bulk) interface and the HID interface of firmware/usb.
//
// The payload is the emulator's 264k profile's (4096 bytes), so the host sizes columns alike;
// the arena is what the 264 KiB leave after the frame buffers, the USB stack's queues and the stack.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "version.h"  // the firmware version every board reports

namespace radbake::board {

inline constexpr const char* kTargetName = "rp2040-pico";
inline constexpr const char* kUsbProduct = "radbake rp2040-pico";

// 264 KiB: 228 KiB of arena, three frame buffers of about 4 KiB, the USB stack's queues (about
// 19 KiB), the session, the stack (linker script) and the boot parameters.
inline constexpr size_t kArenaBytes = 228 * 1024;
inline constexpr uint16_t kMaxPayload = 4096;

}  // namespace radbake::board
