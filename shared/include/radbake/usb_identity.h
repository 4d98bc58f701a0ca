// The USB identity every radbake board enumerates with and the host looks for: one definition for
// the firmware's descriptors (firmware/usb) and the host's transports (host/transport).
//
// VID 0x1209 belongs to pid.codes, which hands PIDs to open-source hardware. Its VID page
// (github.com/pidcodes/pidcodes.github.com, file 1209/index.md) keeps PIDs 0x0000-0x0FFF for
// common tasks such as testing, and the page for 1209:0002 (1209/0002/index.md, likewise
// 1209/000C) is titled "Test PID": anyone may use it for private, in-house testing, it must not
// ship on a device that is redistributed, sold or manufactured, and code that names it should
// warn that the ID is not unique. (1209:0001 is the best-known test PID and so the most crowded
// on a developer's desk; 0002 was read directly from the pid.codes pages.)
//
// WARNING: 1209:0002 is shared by anyone testing in-house. Another gadget on this machine may
// carry it too, which is why the host checks the firmware's handshake before trusting a device.
// Before boards leave the lab, request a PID of our own from pid.codes and change it here and in
// boards/udev/60-radbake.rules, which cannot include this header (a test checks that the two agree).
//
// Freestanding: the firmware includes it as it is.
#pragma once

#include <stdint.h>

namespace radbake {

inline constexpr uint16_t kUsbVendorId = 0x1209;   // pid.codes
inline constexpr uint16_t kUsbProductId = 0x0002;  // pid.codes test PID (see above)

// The interface carrying the bulk link is vendor specific (class 0xFF): the host's libusb
// transport claims the first interface of this class with one bulk OUT and one bulk IN endpoint,
// whatever its number and endpoint addresses.
inline constexpr uint8_t kUsbBulkInterfaceClass = 0xFF;

// The HID interface declares this vendor-defined usage page (HID Usage Tables: 0xFF00-0xFFFF are
// vendor-defined), so the host can tell it from a keyboard on the same device.
inline constexpr uint16_t kHidUsagePage = 0xFF00;

// The RP2040's boot ROM in BOOTSEL mode (Raspberry Pi's VID): `radbake flash` writes the Pico
// image through it, so the udev rule grants it too (the test checks that as well).
inline constexpr uint16_t kRp2040BootromVendorId = 0x2E8A;
inline constexpr uint16_t kRp2040BootromProductId = 0x0003;

}  // namespace radbake
