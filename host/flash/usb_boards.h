// The boards `radbake flash` can reach over libusb: radbake boards (1209:0002) that carry the
// reset interface, and boards in BOOTSEL (the boot ROM's 2e8a:0003), each by serial number. (The
// boot ROM's serial is the flash chip's unique id in hex, as is the radbake firmware's, so one
// board keeps its serial across the reboot.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "transport/usb_ids.h"

namespace radbake::flash {

struct UsbBoard {
  std::string serial;
  std::string path;  // "bus 001 address 004"
  bool openable = false;
  std::string problem;  // why not openable: permission (naming the udev rule), no such interface
};

inline constexpr UsbId kBootromUsbId{kRp2040BootromVendorId, kRp2040BootromProductId};

// Never throws for a missing device; FlashError(io) if libusb cannot start.
std::vector<UsbBoard> list_bootsel_boards();
std::vector<UsbBoard> list_resettable_boards();  // radbake boards with the reset interface

// The one board to use: the one with `serial` if given, else the only one. FlashError no_device,
// several_devices (naming their serials), permission (the udev rule) when it cannot be opened.
UsbBoard choose_board(const std::vector<UsbBoard>& boards, const std::optional<std::string>& serial, const std::string& what);

// Asks the radbake board with `serial` to reboot into BOOTSEL (reset_interface.h's request 0x01);
// it then leaves the bus and the boot ROM enumerates.
void request_bootsel(const std::string& serial);

}  // namespace radbake::flash
