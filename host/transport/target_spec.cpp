#include "transport/target_spec.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "transport/loopback.h"

namespace radbake {
namespace {

constexpr std::string_view grammar =
    "expected emulator, serial:DEVICE, tcp:HOST:PORT, usb[:VID:PID[:SERIAL]], "
    "hid[:VID:PID[:SERIAL]] or qemu:BOARD";

// Every message starts with the whole target, then says which part is wrong and why.
[[noreturn]] void refuse(std::string_view text, const std::string& why) {
  throw std::invalid_argument("--target '" + std::string(text) + "': " + why);
}

// Appended piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "'" + std::string(...).
std::string quoted(std::string_view part) {
  std::string out;
  out.reserve(part.size() + 2);
  out += '\'';
  out += part;
  out += '\'';
  return out;
}

bool is_hex_digit(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

std::uint16_t parse_hex16(std::string_view text, std::string_view part, std::string_view name) {
  bool ok = part.size() == 4;
  for (char c : part) ok = ok && is_hex_digit(c);
  if (!ok) refuse(text, std::string(name) + " " + quoted(part) + " is not 4 hex digits (e.g. 1209)");
  unsigned value = 0;
  std::from_chars(part.data(), part.data() + part.size(), value, 16);
  return static_cast<std::uint16_t>(value);
}

std::uint16_t parse_port(std::string_view text, std::string_view part) {
  unsigned value = 0;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value, 10);
  const bool ok = !part.empty() && error == std::errc() && end == part.data() + part.size() && value >= 1 && value <= 65535 &&
                  part.front() != '+';
  if (!ok) refuse(text, "tcp port " + quoted(part) + " is not a number from 1 to 65535");
  return static_cast<std::uint16_t>(value);
}

SerialTarget parse_serial(std::string_view text, std::string_view rest) {
  if (rest.empty()) refuse(text, "serial needs a device, e.g. serial:/dev/ttyACM0");
  if (rest.front() != '/')
    refuse(text, "serial device " + quoted(rest) + " is not an absolute path (e.g. /dev/" + std::string(rest) + ")");
  if (rest.find('\0') != std::string_view::npos) refuse(text, "serial device contains a NUL byte");
  return SerialTarget{std::string(rest)};
}

TcpTarget parse_tcp(std::string_view text, std::string_view rest) {
  std::string_view host;
  std::string_view port;
  if (!rest.empty() && rest.front() == '[') {
    // [IPv6]:PORT, the bracketed form that keeps the address's colons apart from the port's.
    const auto close = rest.find(']');
    if (close == std::string_view::npos) refuse(text, "tcp host " + quoted(rest) + " lacks its ']'");
    host = rest.substr(1, close - 1);
    if (close + 1 >= rest.size() || rest[close + 1] != ':')
      refuse(text, "tcp needs HOST:PORT, got no port after " + quoted(rest.substr(0, close + 1)));
    port = rest.substr(close + 2);
  } else {
    // The port is after the last colon, so an unbracketed ::1 still works: tcp:::1:5000.
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos) refuse(text, "tcp needs HOST:PORT, got " + quoted(rest) + " with no port");
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host.empty()) refuse(text, "tcp host is empty");
  const std::uint16_t port_number = parse_port(text, port);
  if (!is_loopback_host(host))
    refuse(text, "tcp host " + quoted(host) +
                     " is not loopback: only 127.0.0.0/8, localhost and ::1 are allowed (the "
                     "emulator listens on this machine only)");
  return TcpTarget{std::string(host), port_number};
}

// usb[:VID:PID[:SERIAL]] and hid[...] share one shape. The serial is everything after the PID's
// colon, so a serial may itself contain colons.
template <typename Target>
Target parse_usb_like(std::string_view text, std::string_view scheme, std::string_view rest, bool has_colon) {
  Target target;
  if (!has_colon) return target;
  if (rest.empty())
    refuse(text, "expected VID:PID after '" + std::string(scheme) + ":' (or plain " + std::string(scheme) + " for " +
                     format_usb_id(radbake_usb_id) + ")");
  const auto vid_end = rest.find(':');
  const std::string_view vid = rest.substr(0, vid_end);
  target.id.vid = parse_hex16(text, vid, "VID");
  if (vid_end == std::string_view::npos)
    refuse(text, "VID " + quoted(vid) + " given without a PID; expected " + std::string(scheme) + ":VID:PID");
  rest.remove_prefix(vid_end + 1);
  const auto pid_end = rest.find(':');
  target.id.pid = parse_hex16(text, rest.substr(0, pid_end), "PID");
  if (pid_end == std::string_view::npos) return target;
  const std::string_view serial = rest.substr(pid_end + 1);
  if (serial.empty()) refuse(text, "serial number after the PID is empty");
  for (char c : serial)
    if (c < 0x21 || c > 0x7e)
      refuse(text, "serial number " + quoted(serial) +
                       " has a character that is not printable ASCII (space and control "
                       "characters cannot be matched)");
  target.serial = std::string(serial);
  return target;
}

QemuTarget parse_qemu(std::string_view text, std::string_view rest, bool has_colon) {
  if (!has_colon || rest.empty()) refuse(text, "qemu needs a board, e.g. qemu:m3 or qemu:microbit");
  for (char c : rest)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'))
      refuse(text, "qemu board " + quoted(rest) + " may hold only lowercase letters, digits and '-'");
  return QemuTarget{std::string(rest)};
}

}  // namespace

TargetSpec parse_target(std::string_view text) {
  if (text.empty()) refuse(text, "empty; " + std::string(grammar));
  const auto colon = text.find(':');
  const bool has_colon = colon != std::string_view::npos;
  const std::string_view scheme = text.substr(0, colon);
  const std::string_view rest = has_colon ? text.substr(colon + 1) : std::string_view();
  if (scheme == "emulator") {
    if (has_colon) refuse(text, "emulator takes no parameters, got " + quoted(text.substr(colon)));
    return EmulatorTarget{};
  }
  if (scheme == "serial") return parse_serial(text, rest);
  if (scheme == "tcp") return parse_tcp(text, rest);
  if (scheme == "usb") return parse_usb_like<UsbTarget>(text, scheme, rest, has_colon);
  if (scheme == "hid") return parse_usb_like<HidTarget>(text, scheme, rest, has_colon);
  if (scheme == "qemu") return parse_qemu(text, rest, has_colon);
  refuse(text, "unknown transport " + quoted(scheme) + "; " + std::string(grammar));
}

std::string format_usb_id(UsbId id) {
  char buffer[10];
  std::snprintf(buffer, sizeof buffer, "%04x:%04x", unsigned{id.vid}, unsigned{id.pid});
  return buffer;
}

std::string format_target(const TargetSpec& spec) {
  struct Formatter {
    std::string operator()(const EmulatorTarget&) const { return "emulator"; }
    std::string operator()(const SerialTarget& t) const { return "serial:" + t.device; }
    std::string operator()(const TcpTarget& t) const {
      const bool ipv6 = t.host.find(':') != std::string::npos;
      return "tcp:" + (ipv6 ? "[" + t.host + "]" : t.host) + ":" + std::to_string(t.port);
    }
    std::string operator()(const UsbTarget& t) const { return usb_like("usb", t.id, t.serial); }
    std::string operator()(const HidTarget& t) const { return usb_like("hid", t.id, t.serial); }
    std::string operator()(const QemuTarget& t) const { return "qemu:" + t.board; }
    static std::string usb_like(const char* scheme, UsbId id, const std::optional<std::string>& serial) {
      return std::string(scheme) + ":" + format_usb_id(id) + (serial ? ":" + *serial : "");
    }
  };
  return std::visit(Formatter{}, spec);
}

}  // namespace radbake
