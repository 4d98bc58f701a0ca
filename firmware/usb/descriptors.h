// The device's descriptors: one device, one configuration (a vendor interface with a bulk pair,
// a HID interface with an interrupt pair, picotool's reset interface with none), the HID report descriptor and the strings. Each
// is written into a caller's buffer, little-endian through protocol::WireWriter; 0 if it does not fit.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::fw::usb {

// What the board tells the stack about itself.
struct UsbIdentity {
  const char* product;       // ASCII, up to config::kStringCharsMax characters: "radbake emulator"
  uint16_t device_release;   // bcdDevice (bcd_release)
  const uint8_t* unique_id;  // the board's unique id (flash or chip id): the serial number, in hex
  uint8_t unique_id_bytes;   // 1..config::kUniqueIdBytesMax
};

// bcdDevice for firmware major.minor.patch: 0xJJMN, each field in BCD, clamped to its digits.
constexpr uint16_t bcd_release(uint8_t major, uint8_t minor, uint8_t patch) {
  const auto clamp = [](uint8_t v, uint8_t most) { return v > most ? most : v; };
  const uint8_t j = clamp(major, 99);
  return static_cast<uint16_t>(((j / 10) << 12) | ((j % 10) << 8) | (clamp(minor, 9) << 4) | clamp(patch, 9));
}

inline constexpr uint8_t kStringLanguages = 0, kStringManufacturer = 1, kStringProduct = 2, kStringSerial = 3;
inline constexpr uint8_t kStringCount = 4;
inline constexpr uint16_t kLanguageEnglishUs = 0x0409;

inline constexpr uint8_t kConfigurationValue = 1;
inline constexpr uint8_t kInterfaceCount = 3;

struct EndpointInfo {
  uint8_t address;
  uint8_t transfer_type;
  uint16_t max_packet;
  uint8_t interface;
};
inline constexpr size_t kEndpointCount = 4;
// The configuration's data endpoints, in descriptor order.
extern const EndpointInfo kEndpoints[kEndpointCount];
// kEndpoints' index of an endpoint address, kEndpointCount if it is not one of them.
size_t endpoint_slot(uint8_t address);

size_t device_descriptor(const UsbIdentity& identity, uint8_t* out, size_t capacity);
size_t configuration_descriptor(uint8_t* out, size_t capacity);
size_t hid_descriptor(uint8_t* out, size_t capacity);
size_t hid_report_descriptor(uint8_t* out, size_t capacity);
// 0 for an index with no string, or a string too long to fit.
size_t string_descriptor(const UsbIdentity& identity, uint8_t index, uint8_t* out, size_t capacity);

}  // namespace radbake::fw::usb
