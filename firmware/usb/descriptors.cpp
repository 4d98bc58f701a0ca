#include "usb/descriptors.h"

#include "radbake/protocol/hid_report.h"
#include "radbake/protocol/wire.h"
#include "radbake/usb_identity.h"
#include "usb/reset_interface.h"
#include "usb/usb_config.h"
#include "usb/usb_spec.h"

namespace radbake::fw::usb {
namespace {

using protocol::WireWriter;

// Vendor usage page, one application collection, a 64-byte input and a 64-byte output report,
// no report IDs: the reports radbake/protocol/hid_report.h frames the stream in.
constexpr uint8_t kReportDescriptor[] = {
    0x06,
    kHidUsagePage & 0xFF,
    kHidUsagePage >> 8,  // Usage Page (vendor)
    0x09,
    0x01,  // Usage (1)
    0xA1,
    0x01,  // Collection (Application)
    0x09,
    0x02,  //   Usage (2)
    0x15,
    0x00,  //   Logical Minimum (0)
    0x26,
    0xFF,
    0x00,  //   Logical Maximum (255)
    0x75,
    0x08,  //   Report Size (8)
    0x95,
    protocol::kHidReportBytes,  //   Report Count (64)
    0x81,
    0x02,  //   Input (Data, Variable, Absolute)
    0x09,
    0x03,  //   Usage (3)
    0x91,
    0x02,  //   Output (Data, Variable, Absolute)
    0xC0,  // End Collection
};

constexpr size_t kConfigurationBytes = 9 + (9 + 7 + 7) + (9 + 9 + 7 + 7) + 9;

void endpoint(WireWriter& w, const EndpointInfo& e, uint8_t interval) {
  w.u8(7);
  w.u8(descriptor::endpoint);
  w.u8(e.address);
  w.u8(e.transfer_type);
  w.u16(e.max_packet);
  w.u8(interval);
}

// Subclass and protocol 0 (HID: not a boot device) unless given.
void interface(WireWriter& w, uint8_t number, uint8_t klass, uint8_t endpoints, uint8_t subclass = 0, uint8_t protocol = 0) {
  w.u8(9);
  w.u8(descriptor::interface);
  w.u8(number);
  w.u8(0);  // alternate setting
  w.u8(endpoints);
  w.u8(klass);
  w.u8(subclass);
  w.u8(protocol);
  w.u8(0);  // no interface string
}

void hid(WireWriter& w) {
  w.u8(9);
  w.u8(descriptor::hid);
  w.u16(0x0111);  // HID 1.11
  w.u8(0);        // no country
  w.u8(1);        // one class descriptor follows: the report descriptor
  w.u8(descriptor::hid_report);
  w.u16(sizeof kReportDescriptor);
}

size_t finish(const WireWriter& w) { return w.ok() ? w.size() : 0; }

char hex_digit(uint8_t nibble) { return static_cast<char>(nibble < 10 ? '0' + nibble : 'A' + nibble - 10); }

// A string descriptor of `chars` ASCII characters, each given by char_at(k), in UTF-16LE.
template <typename CharAt>
size_t ascii_string(size_t chars, CharAt char_at, uint8_t* out, size_t capacity) {
  if (chars > config::kStringCharsMax) return 0;
  WireWriter w(out, capacity);
  w.u8(static_cast<uint8_t>(2 + 2 * chars));
  w.u8(descriptor::string);
  for (size_t k = 0; k < chars; ++k) w.u16(static_cast<uint8_t>(char_at(k)));
  return finish(w);
}

size_t text_length(const char* text) {
  size_t n = 0;
  while (n <= config::kStringCharsMax && text[n] != '\0') ++n;  // past the limit: refused by the caller
  return n;
}

}  // namespace

const EndpointInfo kEndpoints[kEndpointCount] = {
    {config::kBulkOut, transfer::bulk, config::kMaxPacket, config::kVendorInterface},
    {config::kBulkIn, transfer::bulk, config::kMaxPacket, config::kVendorInterface},
    {config::kHidIn, transfer::interrupt, config::kMaxPacket, config::kHidInterface},
    {config::kHidOut, transfer::interrupt, config::kMaxPacket, config::kHidInterface},
};

size_t endpoint_slot(uint8_t address) {
  for (size_t k = 0; k < kEndpointCount; ++k)
    if (kEndpoints[k].address == address) return k;
  return kEndpointCount;
}

size_t device_descriptor(const UsbIdentity& identity, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u8(18);
  w.u8(descriptor::device);
  w.u16(0x0200);  // USB 2.0
  w.u8(0);        // class, subclass, protocol: given per interface
  w.u8(0);
  w.u8(0);
  w.u8(config::kMaxPacket0);
  w.u16(kUsbVendorId);
  w.u16(kUsbProductId);
  w.u16(identity.device_release);
  w.u8(kStringManufacturer);
  w.u8(kStringProduct);
  w.u8(kStringSerial);
  w.u8(1);  // one configuration
  return finish(w);
}

size_t configuration_descriptor(uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u8(9);
  w.u8(descriptor::configuration);
  w.u16(kConfigurationBytes);
  w.u8(kInterfaceCount);
  w.u8(kConfigurationValue);
  w.u8(0);     // no configuration string
  w.u8(0x80);  // bus powered, no remote wakeup
  w.u8(config::kMaxPowerMilliamps / 2);
  interface(w, config::kVendorInterface, kUsbBulkInterfaceClass, 2);
  endpoint(w, kEndpoints[0], 0);
  endpoint(w, kEndpoints[1], 0);
  interface(w, config::kHidInterface, 0x03, 2);
  hid(w);
  endpoint(w, kEndpoints[2], config::kHidIntervalMs);
  endpoint(w, kEndpoints[3], config::kHidIntervalMs);
  interface(w, config::kResetInterface, kResetInterfaceClass, 0, kResetInterfaceSubclass, kResetInterfaceProtocol);
  if (w.ok() && w.size() != kConfigurationBytes) return 0;  // wTotalLength would lie
  return finish(w);
}

size_t hid_descriptor(uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  hid(w);
  return finish(w);
}

size_t hid_report_descriptor(uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.bytes(kReportDescriptor, sizeof kReportDescriptor);
  return finish(w);
}

size_t string_descriptor(const UsbIdentity& identity, uint8_t index, uint8_t* out, size_t capacity) {
  switch (index) {
    case kStringLanguages: {
      WireWriter w(out, capacity);
      w.u8(4);
      w.u8(descriptor::string);
      w.u16(kLanguageEnglishUs);
      return finish(w);
    }
    case kStringManufacturer:
      return ascii_string(
          text_length(config::kManufacturer), [](size_t k) { return config::kManufacturer[k]; }, out, capacity);
    case kStringProduct:
      return ascii_string(
          text_length(identity.product), [&](size_t k) { return identity.product[k]; }, out, capacity);
    case kStringSerial: {
      if (identity.unique_id_bytes == 0 || identity.unique_id_bytes > config::kUniqueIdBytesMax) return 0;
      const uint8_t* id = identity.unique_id;
      return ascii_string(
          2u * identity.unique_id_bytes,
          [id](size_t k) { return hex_digit(static_cast<uint8_t>(k % 2 == 0 ? id[k / 2] >> 4 : id[k / 2] & 0x0F)); }, out,
          capacity);
    }
    default: return 0;
  }
}

}  // namespace radbake::fw::usb
