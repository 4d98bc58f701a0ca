// Enumeration as Linux runs it, answered byte for byte with the descriptors written out here by
// hand from USB 2.0 chapter 9 and HID 1.11 (not from the code under test).
#include <gtest/gtest.h>

#include <string>

#include "radbake/protocol/hid_report.h"
#include "radbake/usb_identity.h"
#include "transport/usb_ids.h"
#include "usb/reset_interface.h"
#include "usb/test_device.h"
#include "usb/usb_config.h"

namespace radbake::fw::usb::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

const Bytes kDevice = {0x12, 0x01, 0x00, 0x02, 0x00, 0x00, 0x00, 0x40, 0x09,
                       0x12, 0x02, 0x00, 0x10, 0x00, 0x01, 0x02, 0x03, 0x01};

const Bytes kConfiguration = {
    0x09, 0x02, 0x49, 0x00, 0x03, 0x01, 0x00, 0x80, 0x32,  // 73 bytes, 3 interfaces, bus powered, 100 mA
    0x09, 0x04, 0x00, 0x00, 0x02, 0xFF, 0x00, 0x00, 0x00,  // interface 0: vendor, 2 endpoints
    0x07, 0x05, 0x01, 0x02, 0x40, 0x00, 0x00,              // EP1 OUT bulk 64
    0x07, 0x05, 0x81, 0x02, 0x40, 0x00, 0x00,              // EP1 IN bulk 64
    0x09, 0x04, 0x01, 0x00, 0x02, 0x03, 0x00, 0x00, 0x00,  // interface 1: HID, no boot protocol
    0x09, 0x21, 0x11, 0x01, 0x00, 0x01, 0x22, 0x19, 0x00,  // HID 1.11, a 25-byte report descriptor
    0x07, 0x05, 0x82, 0x03, 0x40, 0x00, 0x01,              // EP2 IN interrupt 64, 1 ms
    0x07, 0x05, 0x02, 0x03, 0x40, 0x00, 0x01,              // EP2 OUT interrupt 64, 1 ms
    0x09, 0x04, 0x02, 0x00, 0x00, 0xFF, 0x00, 0x01, 0x00,  // interface 2: picotool's reset (vendor 0/1), no endpoints
};

const Bytes kReportDescriptor = {
    0x06, 0x00, 0xFF,  // Usage Page (0xFF00, vendor)
    0x09, 0x01,        // Usage (1)
    0xA1, 0x01,        // Collection (Application)
    0x09, 0x02,        //   Usage (2)
    0x15, 0x00,        //   Logical Minimum (0)
    0x26, 0xFF, 0x00,  //   Logical Maximum (255)
    0x75, 0x08,        //   Report Size (8)
    0x95, 0x40,        //   Report Count (64)
    0x81, 0x02,        //   Input (Data, Variable, Absolute)
    0x09, 0x03,        //   Usage (3)
    0x91, 0x02,        //   Output (Data, Variable, Absolute)
    0xC0,              // End Collection
};

// A string descriptor as a host decodes it: length, type 3, UTF-16LE.
Bytes string_descriptor_of(const std::u16string& text) {
  Bytes out = {static_cast<std::uint8_t>(2 + 2 * text.size()), 0x03};
  for (char16_t c : text) {
    out.push_back(static_cast<std::uint8_t>(c & 0xFF));
    out.push_back(static_cast<std::uint8_t>(c >> 8));
  }
  return out;
}

using Enumeration = UsbDevice;

TEST_F(Enumeration, AnswersLinuxsSequenceByteForByte) {
  // The first request, at address 0, asks for 64 bytes and reads only the short answer.
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 64)), kDevice);
  bus.bus_reset();

  // SET_ADDRESS takes effect only once its status stage is over.
  const auto set_address = fake::setup_packet(kOutDevice, request::set_address, 5, 0, 0);
  bus.send_setup(set_address);
  EXPECT_EQ(bus.device_address, 0) << "the address changed before the status stage";
  const fake::ControlResult r = bus.finish_control(set_address);
  EXPECT_FALSE(r.stalled);
  EXPECT_EQ(r.problem, "");
  EXPECT_EQ(bus.device_address, 5);
  EXPECT_EQ(usbd_address(), 5);

  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 18)), kDevice);
  EXPECT_EQ(accepted(get_descriptor(descriptor::configuration, 0, 9)), Bytes(kConfiguration.begin(), kConfiguration.begin() + 9));
  EXPECT_EQ(accepted(get_descriptor(descriptor::configuration, 0, 73)), kConfiguration);
  EXPECT_EQ(accepted(get_descriptor(descriptor::string, 0, 255)), (Bytes{0x04, 0x03, 0x09, 0x04}));
  EXPECT_EQ(accepted(get_descriptor(descriptor::string, 2, 255, 0x0409)), string_descriptor_of(u"radbake emulator"));
  EXPECT_EQ(accepted(get_descriptor(descriptor::string, 1, 255, 0x0409)), string_descriptor_of(u"radbake"));
  EXPECT_EQ(accepted(get_descriptor(descriptor::string, 3, 255, 0x0409)), string_descriptor_of(u"E6616408432A192F"));

  EXPECT_FALSE(usbd_configured());
  accepted(fake::setup_packet(kOutDevice, request::set_configuration, 1, 0, 0));
  EXPECT_TRUE(usbd_configured());
  EXPECT_EQ(accepted(fake::setup_packet(kInDevice, request::get_configuration, 0, 0, 1)), Bytes{1});
  // The endpoints the configuration names are open, as its descriptor sizes them.
  for (std::uint8_t ep : {0x01, 0x81, 0x02, 0x82}) {
    EXPECT_TRUE(bus.endpoint(ep).open) << int{ep};
    EXPECT_EQ(bus.endpoint(ep).max_packet, 64) << int{ep};
  }
  EXPECT_EQ(bus.endpoint(0x01).type, transfer::bulk);
  EXPECT_EQ(bus.endpoint(0x82).type, transfer::interrupt);

  // usbhid: SET_IDLE (its answer ignored by Linux, accepted here), then the report descriptor.
  accepted(fake::setup_packet(kOutClassInterface, request::hid_set_idle, 0, 1, 0));
  EXPECT_EQ(accepted(fake::setup_packet(kInInterface, request::get_descriptor, 0x2200, 1, 25)), kReportDescriptor);
  EXPECT_EQ(accepted(fake::setup_packet(kInInterface, request::get_descriptor, 0x2100, 1, 9)),
            Bytes(kConfiguration.begin() + 41, kConfiguration.begin() + 50));
}

TEST_F(Enumeration, EndsAShortAnswerOnAPacketBoundaryWithAZeroLengthPacket) {
  // A product name of the longest length, 31 characters, is a 64-byte string descriptor. Windows
  // asks for 255 bytes: 64 come, and the host must be told that is all.
  const std::u16string name = u"radbake board of 31 characters.";
  const UsbIdentity longest{"radbake board of 31 characters.", kIdentity.device_release, kUniqueId, sizeof kUniqueId};
  usbd_init(longest);
  bus.bus_reset();
  const fake::ControlResult r = bus.control(get_descriptor(descriptor::string, kStringProduct, 255));
  EXPECT_FALSE(r.stalled);
  EXPECT_EQ(r.problem, "");
  EXPECT_EQ(r.data, string_descriptor_of(name));
  EXPECT_EQ(r.data.size(), 64u);
  EXPECT_TRUE(r.ended_by_zlp);
  // Exactly as much as asked: no zero-length packet.
  const fake::ControlResult exact = bus.control(get_descriptor(descriptor::string, kStringProduct, 64));
  EXPECT_FALSE(exact.ended_by_zlp);
  EXPECT_EQ(exact.data, string_descriptor_of(name));
  // Nor after an answer that is not a multiple of 64 (the 73-byte configuration).
  const fake::ControlResult configuration = bus.control(get_descriptor(descriptor::configuration, 0, 255));
  EXPECT_FALSE(configuration.ended_by_zlp);
  EXPECT_EQ(configuration.data, kConfiguration);
}

TEST_F(Enumeration, TruncatesEveryDescriptorToWLength) {
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 8)), Bytes(kDevice.begin(), kDevice.begin() + 8));
  EXPECT_EQ(accepted(get_descriptor(descriptor::configuration, 0, 40)),
            Bytes(kConfiguration.begin(), kConfiguration.begin() + 40));
  EXPECT_EQ(accepted(get_descriptor(descriptor::string, 3, 2)), (Bytes{34, 0x03}));
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 0xFFFF)), kDevice);
}

TEST_F(Enumeration, StallsTheDeviceQualifierAsAFullSpeedOnlyDevice) {
  EXPECT_TRUE(stalled(get_descriptor(descriptor::device_qualifier, 0, 10)));
  EXPECT_TRUE(stalled(get_descriptor(descriptor::other_speed_configuration, 0, 9)));
  // EP0 recovers at the next SETUP.
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 18)), kDevice);
}

// The hand-written descriptors above carry the identity radbake/usb_identity.h gives the host to
// look for (so the stack's descriptors, equal to them, do too).
TEST(UsbIdentity, MatchesWhatTheHostLooksFor) {
  EXPECT_EQ(kDevice[8] | kDevice[9] << 8, radbake::kUsbVendorId);
  EXPECT_EQ(kDevice[10] | kDevice[11] << 8, radbake::kUsbProductId);
  EXPECT_EQ(radbake::radbake_usb_id, (radbake::UsbId{radbake::kUsbVendorId, radbake::kUsbProductId}));
  EXPECT_EQ(kConfiguration[9 + 5], radbake::kUsbBulkInterfaceClass) << "interface 0's class";
  // picotool finds the reset interface by class, subclass and protocol.
  EXPECT_EQ(kConfiguration[64 + 5], kResetInterfaceClass);
  EXPECT_EQ(kConfiguration[64 + 6], kResetInterfaceSubclass);
  EXPECT_EQ(kConfiguration[64 + 7], kResetInterfaceProtocol);
  EXPECT_EQ(kConfiguration[64 + 2], config::kResetInterface);
  EXPECT_EQ(kReportDescriptor[1] | kReportDescriptor[2] << 8, radbake::kHidUsagePage);
  EXPECT_EQ(kReportDescriptor[17], radbake::protocol::kHidReportBytes) << "Report Count";
}

TEST(UsbIdentity, SerialNumbersDifferPerBoardAndEncodeEveryNibble) {
  const std::uint8_t a[] = {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF};
  const std::uint8_t b[] = {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEE};
  std::uint8_t out_a[64], out_b[64];
  const std::size_t na = string_descriptor({"x", 0, a, sizeof a}, kStringSerial, out_a, sizeof out_a);
  const std::size_t nb = string_descriptor({"x", 0, b, sizeof b}, kStringSerial, out_b, sizeof out_b);
  EXPECT_EQ(Bytes(out_a, out_a + na), string_descriptor_of(u"0123456789ABCDEF"));
  EXPECT_EQ(Bytes(out_b, out_b + nb), string_descriptor_of(u"0123456789ABCDEE"));
  // No id, or one too long for the string: no serial rather than a wrong one.
  const std::uint8_t long_id[config::kUniqueIdBytesMax + 1] = {};
  EXPECT_EQ(string_descriptor({"x", 0, a, 0}, kStringSerial, out_a, sizeof out_a), 0u);
  EXPECT_EQ(string_descriptor({"x", 0, long_id, sizeof long_id}, kStringSerial, out_a, sizeof out_a), 0u);
}

TEST(UsbIdentity, ReleaseNumberIsTheFirmwareVersionInBcd) {
  EXPECT_EQ(bcd_release(0, 1, 0), 0x0010);
  EXPECT_EQ(bcd_release(12, 3, 4), 0x1234);
  EXPECT_EQ(bcd_release(123, 45, 6), 0x9996);  // clamped: 99.9.6
}

}  // namespace
}  // namespace radbake::fw::usb::test
