// The --target grammar: where the host finds a target.
//
//   emulator                     the firmware built as a host program (started by its board)
//   serial:DEVICE                a tty, e.g. serial:/dev/ttyACM0
//   tcp:HOST:PORT                the emulator's TCP mode; loopback only (127.0.0.0/8, localhost,
//                                ::1 or [::1]), because nothing else is ever a radbake target
//   usb[:VID:PID[:SERIAL]]       USB bulk (libusb); VID and PID 4 hex digits each
//   hid[:VID:PID[:SERIAL]]       USB HID reports (hidapi)
//   qemu:BOARD                   a firmware image under qemu-system-arm, started by the host
//                                (host/target/qemu_target.h): BOARD names boards/qemu-BOARD
//
// usb and hid without VID:PID mean the project's own ID (usb_ids.h). A parse error is a
// std::invalid_argument whose message quotes the whole target and names the part that is wrong.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "transport/usb_ids.h"

namespace radbake {

struct EmulatorTarget {
  friend bool operator==(const EmulatorTarget&, const EmulatorTarget&) = default;
};
struct SerialTarget {
  std::string device;  // absolute path of the tty
  friend bool operator==(const SerialTarget&, const SerialTarget&) = default;
};
struct TcpTarget {
  std::string host;  // a loopback name or literal, IPv6 without brackets
  std::uint16_t port = 0;
  friend bool operator==(const TcpTarget&, const TcpTarget&) = default;
};
struct UsbTarget {
  UsbId id = radbake_usb_id;
  std::optional<std::string> serial;  // the iSerialNumber string; none means any
  friend bool operator==(const UsbTarget&, const UsbTarget&) = default;
};
struct HidTarget {
  UsbId id = radbake_usb_id;
  std::optional<std::string> serial;
  friend bool operator==(const HidTarget&, const HidTarget&) = default;
};

struct QemuTarget {
  std::string board;  // m3, microbit: lowercase letters, digits and '-'; which exist is the launcher's to say
  friend bool operator==(const QemuTarget&, const QemuTarget&) = default;
};

using TargetSpec = std::variant<EmulatorTarget, SerialTarget, TcpTarget, UsbTarget, HidTarget, QemuTarget>;

// Parses and validates one --target value; throws std::invalid_argument.
TargetSpec parse_target(std::string_view text);

// The canonical spelling, which parse_target reads back to the same spec ("usb:1209:0002:AB12",
// "tcp:[::1]:5000"). Transports' describe() returns this.
std::string format_target(const TargetSpec& spec);

// "1209:0002": VID and PID as 4 lowercase hex digits each.
std::string format_usb_id(UsbId id);

}  // namespace radbake
