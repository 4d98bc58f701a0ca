// The reset interface: picotool's way to reboot a running board (into the boot ROM's BOOTSEL mode,
// to be flashed, or plainly) without a button. A vendor interface with no endpoints (class 0xFF,
// subclass 0x00, protocol 0x01) and two class requests to it, host to device, no data stage:
//   0x01  reboot into BOOTSEL; wValue's low 7 bits: the boot ROM interfaces to disable (picotool
//         sends 0: both mass storage and PICOBOOT stay)
//   0x02  reboot into the flashed firmware (wValue 0)
// The stack acknowledges the request and reboots only once its status stage completed, so the host
// sees the request succeed before the device leaves the bus (pico-sdk reboots at once for 0x01 and
// leaves the host to ignore the error).
#pragma once

#include <stdint.h>

namespace radbake::fw::usb {

inline constexpr uint8_t kResetInterfaceClass = 0xFF, kResetInterfaceSubclass = 0x00, kResetInterfaceProtocol = 0x01;
inline constexpr uint8_t kResetRequestBootsel = 0x01, kResetRequestFlash = 0x02;

}  // namespace radbake::fw::usb

namespace radbake::fw {

// Defined by every board that links the USB stack: reboot now, into the boot ROM's USB mode
// (to_bootsel) or into this firmware; `disable_mask` is the BOOTSEL request's wValue & 0x7F.
// A board that cannot (the emulator) reports the request and returns; the stack carries on.
void board_reboot(bool to_bootsel, uint8_t disable_mask);

}  // namespace radbake::fw
