#include "transport/target_spec.h"

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <stdexcept>
#include <string>

namespace radbake {
namespace {

// The message of the std::invalid_argument that parse_target throws for `text` ("" if none).
std::string refusal(const std::string& text) {
  try {
    parse_target(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TargetSpec, ParsesEmulator) { EXPECT_EQ(parse_target("emulator"), TargetSpec(EmulatorTarget{})); }

TEST(TargetSpec, ParsesSerialDevicePath) {
  EXPECT_EQ(parse_target("serial:/dev/ttyACM0"), TargetSpec(SerialTarget{"/dev/ttyACM0"}));
  // Everything after "serial:" is the path, colons included (by-id names have them).
  EXPECT_EQ(parse_target("serial:/dev/serial/by-id/usb-radbake_AB:12-if00"),
            TargetSpec(SerialTarget{"/dev/serial/by-id/usb-radbake_AB:12-if00"}));
}

TEST(TargetSpec, ParsesLoopbackTcpForms) {
  EXPECT_EQ(parse_target("tcp:127.0.0.1:5555"), TargetSpec(TcpTarget{"127.0.0.1", 5555}));
  EXPECT_EQ(parse_target("tcp:127.3.4.5:1"), TargetSpec(TcpTarget{"127.3.4.5", 1}));
  EXPECT_EQ(parse_target("tcp:localhost:65535"), TargetSpec(TcpTarget{"localhost", 65535}));
  EXPECT_EQ(parse_target("tcp:LocalHost:80"), TargetSpec(TcpTarget{"LocalHost", 80}));
  EXPECT_EQ(parse_target("tcp:[::1]:7000"), TargetSpec(TcpTarget{"::1", 7000}));
  EXPECT_EQ(parse_target("tcp:::1:7000"), TargetSpec(TcpTarget{"::1", 7000}));
}

TEST(TargetSpec, UsbAndHidDefaultToTheProjectId) {
  const auto usb = std::get<UsbTarget>(parse_target("usb"));
  EXPECT_EQ(usb.id, radbake_usb_id);
  EXPECT_FALSE(usb.serial.has_value());
  const auto hid = std::get<HidTarget>(parse_target("hid"));
  EXPECT_EQ(hid.id, radbake_usb_id);
  EXPECT_FALSE(hid.serial.has_value());
  EXPECT_EQ(radbake_usb_id, (UsbId{0x1209, 0x0002}));
}

TEST(TargetSpec, ParsesVidPidAndSerial) {
  EXPECT_EQ(parse_target("usb:1209:0002"), TargetSpec(UsbTarget{{0x1209, 0x0002}, std::nullopt}));
  EXPECT_EQ(parse_target("usb:CAFE:bEeF:AB12"), TargetSpec(UsbTarget{{0xCAFE, 0xBEEF}, "AB12"}));
  EXPECT_EQ(parse_target("hid:1209:0002:E6614C:3"), TargetSpec(HidTarget{{0x1209, 0x0002}, "E6614C:3"}));
}

TEST(TargetSpec, ParsesQemuBoards) {
  EXPECT_EQ(parse_target("qemu:m3"), TargetSpec(QemuTarget{"m3"}));
  EXPECT_EQ(parse_target("qemu:microbit"), TargetSpec(QemuTarget{"microbit"}));
  EXPECT_EQ(parse_target("qemu:m3-v2"), TargetSpec(QemuTarget{"m3-v2"}));
}

TEST(TargetSpec, FormatIsCanonicalAndReadsBack) {
  for (const char* text : {"emulator", "serial:/dev/ttyUSB0", "tcp:127.0.0.1:5555", "tcp:[::1]:7000", "usb:1209:0002",
                           "usb:cafe:beef:AB12", "hid:1209:0002:X-1", "qemu:microbit"}) {
    EXPECT_EQ(format_target(parse_target(text)), text);
  }
  EXPECT_EQ(format_target(parse_target("usb")), "usb:1209:0002");
  EXPECT_EQ(format_target(parse_target("usb:CAFE:BEEF")), "usb:cafe:beef");
  EXPECT_EQ(format_target(parse_target("tcp:::1:9")), "tcp:[::1]:9");
}

struct BadTarget {
  const char* text;
  const char* message_part;  // the message must quote the bad part and say what is wrong
};

void PrintTo(const BadTarget& bad, std::ostream* out) { *out << "'" << bad.text << "'"; }

// "usb:12G9:0002" → "usb_12G9_0002", so ctest names say which target failed.
std::string case_name(const testing::TestParamInfo<BadTarget>& info) {
  std::string name = std::to_string(info.index) + "_";
  for (const char* c = info.param.text; *c != '\0'; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return name;
}

class TargetSpecRefuses : public testing::TestWithParam<BadTarget> {};

TEST_P(TargetSpecRefuses, WithAMessageNamingTheBadPart) {
  const BadTarget bad = GetParam();
  const std::string message = refusal(bad.text);
  ASSERT_FALSE(message.empty()) << bad.text << " was accepted";
  EXPECT_NE(message.find("--target '" + std::string(bad.text) + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(bad.message_part), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TargetSpecRefuses,
    testing::Values(
        BadTarget{"", "empty"}, BadTarget{"bluetooth:AA", "unknown transport 'bluetooth'"},
        BadTarget{"USB", "unknown transport 'USB'"}, BadTarget{"emulator:fast", "emulator takes no parameters, got ':fast'"},
        BadTarget{"serial:", "serial needs a device"},
        BadTarget{"serial:ttyACM0", "serial device 'ttyACM0' is not an absolute path"}, BadTarget{"tcp:", "tcp needs HOST:PORT"},
        BadTarget{"tcp:localhost", "'localhost' with no port"}, BadTarget{"tcp::5555", "tcp host is empty"},
        BadTarget{"tcp:127.0.0.1:", "tcp port '' is not a number"},
        BadTarget{"tcp:127.0.0.1:0", "tcp port '0' is not a number from 1 to 65535"},
        BadTarget{"tcp:127.0.0.1:65536", "tcp port '65536'"}, BadTarget{"tcp:127.0.0.1:+80", "tcp port '+80'"},
        BadTarget{"tcp:127.0.0.1:80x", "tcp port '80x'"},
        BadTarget{"tcp:192.168.1.5:5555", "tcp host '192.168.1.5' is not loopback"},
        BadTarget{"tcp:10.0.0.1:5555", "tcp host '10.0.0.1' is not loopback"},
        BadTarget{"tcp:example.com:80", "tcp host 'example.com' is not loopback"},
        BadTarget{"tcp:128.0.0.1:80", "tcp host '128.0.0.1' is not loopback"},
        BadTarget{"tcp:127.1:80", "tcp host '127.1' is not loopback"},
        BadTarget{"tcp:[::2]:80", "tcp host '::2' is not loopback"}, BadTarget{"tcp:[::1:80", "lacks its ']'"},
        BadTarget{"tcp:[::1]80", "no port after '[::1]'"}, BadTarget{"usb:", "expected VID:PID after 'usb:'"},
        BadTarget{"usb:1209", "VID '1209' given without a PID"}, BadTarget{"usb:12G9:0002", "VID '12G9' is not 4 hex digits"},
        BadTarget{"usb:209:0002", "VID '209' is not 4 hex digits"},
        BadTarget{"usb:1209:00002", "PID '00002' is not 4 hex digits"}, BadTarget{"usb:1209:", "PID '' is not 4 hex digits"},
        BadTarget{"usb:1209:0002:", "serial number after the PID is empty"},
        BadTarget{"hid:1209:0002:A B", "serial number 'A B' has a character that is not printable"},
        BadTarget{"hid:x:0002", "VID 'x' is not 4 hex digits"}, BadTarget{"hid:1209:zz", "PID 'zz' is not 4 hex digits"},
        BadTarget{"qemu", "qemu needs a board"}, BadTarget{"qemu:", "qemu needs a board"},
        BadTarget{"qemu:M3", "qemu board 'M3' may hold only lowercase letters"},
        BadTarget{"qemu:m3:fast", "qemu board 'm3:fast' may hold only"}),
    case_name);

}  // namespace
}  // namespace radbake
