// The parts of USB 2.0 chapter 9 and HID 1.11 the stack speaks: the SETUP packet, request and
// descriptor codes. Values are the specification's; names follow it.
#pragma once

#include <stdint.h>

namespace radbake::fw::usb {

struct SetupPacket {
  uint8_t request_type;  // bmRequestType: direction (bit 7), type (bits 6-5), recipient (4-0)
  uint8_t request;       // bRequest
  uint16_t value;        // wValue
  uint16_t index;        // wIndex
  uint16_t length;       // wLength: bytes of the data stage, the most the host accepts for IN
};

inline constexpr uint8_t kSetupBytes = 8;

constexpr SetupPacket parse_setup(const uint8_t (&b)[kSetupBytes]) {
  return {b[0], b[1], static_cast<uint16_t>(b[2] | b[3] << 8), static_cast<uint16_t>(b[4] | b[5] << 8),
          static_cast<uint16_t>(b[6] | b[7] << 8)};
}

constexpr bool is_in(const SetupPacket& s) { return (s.request_type & 0x80u) != 0; }
constexpr uint8_t request_kind(const SetupPacket& s) { return static_cast<uint8_t>((s.request_type >> 5) & 3u); }
constexpr uint8_t recipient(const SetupPacket& s) { return static_cast<uint8_t>(s.request_type & 0x1Fu); }

namespace kind {
inline constexpr uint8_t standard = 0, klass = 1, vendor = 2;
}
namespace to {
inline constexpr uint8_t device = 0, interface = 1, endpoint = 2;
}

namespace request {
inline constexpr uint8_t get_status = 0, clear_feature = 1, set_feature = 3, set_address = 5, get_descriptor = 6,
                         set_descriptor = 7, get_configuration = 8, set_configuration = 9, get_interface = 10, set_interface = 11,
                         synch_frame = 12;
// HID class requests (HID 1.11, 7.2).
inline constexpr uint8_t hid_get_report = 0x01, hid_get_idle = 0x02, hid_get_protocol = 0x03, hid_set_report = 0x09,
                         hid_set_idle = 0x0A, hid_set_protocol = 0x0B;
}  // namespace request

namespace descriptor {
inline constexpr uint8_t device = 1, configuration = 2, string = 3, interface = 4, endpoint = 5, device_qualifier = 6,
                         other_speed_configuration = 7, hid = 0x21, hid_report = 0x22;
}

namespace feature {
inline constexpr uint16_t endpoint_halt = 0, device_remote_wakeup = 1, test_mode = 2;
}

namespace transfer {
inline constexpr uint8_t control = 0, isochronous = 1, bulk = 2, interrupt = 3;
}

inline constexpr uint8_t kDirIn = 0x80;
constexpr bool endpoint_is_in(uint8_t address) { return (address & kDirIn) != 0; }
constexpr uint8_t endpoint_number(uint8_t address) { return static_cast<uint8_t>(address & 0x0Fu); }

}  // namespace radbake::fw::usb
