// Finding the board's link interface in its configuration descriptor. Pure: it reads the
// descriptor structs libusb fills in, so tests can hand it descriptors they build themselves.
#pragma once

#include <cstdint>
#include <optional>

struct libusb_config_descriptor;

namespace radbake {

struct UsbBulkInterface {
  std::uint8_t interface_number = 0;
  std::uint8_t alt_setting = 0;
  std::uint8_t endpoint_out = 0;     // address, direction bit clear
  std::uint8_t endpoint_in = 0;      // address, direction bit (0x80) set
  std::uint16_t max_packet_out = 0;  // wMaxPacketSize: 64 at full speed, 512 at high speed
  std::uint16_t max_packet_in = 0;
};

// The first interface setting of class kUsbBulkInterfaceClass (0xFF, vendor specific) with
// exactly one bulk OUT and one bulk IN endpoint (endpoints of other types are allowed beside
// them). Addresses and packet sizes come from the descriptor: the firmware may number or size them
// as its controller likes.
std::optional<UsbBulkInterface> find_vendor_bulk_interface(const libusb_config_descriptor& config);

}  // namespace radbake
