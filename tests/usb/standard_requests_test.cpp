// Chapter 9's requests beyond enumeration: status, halts and their recovery, interfaces, and
// malformed requests stalled (not acted on, not crashing), EP0 working again at the next SETUP.
#include <gtest/gtest.h>

#include "usb/test_device.h"
#include "usb/vendor_class.h"

namespace radbake::fw::usb::test {
namespace {

using Bytes = std::vector<std::uint8_t>;
using StandardRequests = UsbDevice;

std::array<std::uint8_t, 8> endpoint_status(std::uint16_t ep) {
  return fake::setup_packet(kInEndpoint, request::get_status, 0, ep, 2);
}
std::array<std::uint8_t, 8> halt(std::uint8_t ep, bool set) {
  return fake::setup_packet(kOutEndpoint, set ? request::set_feature : request::clear_feature, feature::endpoint_halt, ep, 0);
}

TEST_F(StandardRequests, GetStatusOfDeviceInterfaceAndEndpoint) {
  EXPECT_EQ(accepted(fake::setup_packet(kInDevice, request::get_status, 0, 0, 2)), (Bytes{0, 0}));
  EXPECT_EQ(accepted(endpoint_status(0x80)), (Bytes{0, 0}));
  // Interface and data endpoint status exist only in the configured state.
  EXPECT_TRUE(stalled(fake::setup_packet(kInInterface, request::get_status, 0, 0, 2)));
  EXPECT_TRUE(stalled(endpoint_status(0x81)));
  configure();
  EXPECT_EQ(accepted(fake::setup_packet(kInInterface, request::get_status, 0, 1, 2)), (Bytes{0, 0}));
  EXPECT_EQ(accepted(endpoint_status(0x81)), (Bytes{0, 0}));
}

TEST_F(StandardRequests, HaltStallsTheEndpointAndClearingItRecoversWithDataToggleZero) {
  configure();
  // Two packets go out: the toggle moves on to DATA0 again, then one more makes it DATA1.
  const std::uint8_t bytes[65] = {1, 2, 3};
  ASSERT_EQ(vendor_write(bytes, sizeof bytes), sizeof bytes);
  std::vector<std::size_t> sizes;
  EXPECT_EQ(bus.read_transfer(0x81, &sizes).size(), 65u);
  EXPECT_EQ(sizes, (std::vector<std::size_t>{64, 1}));
  EXPECT_EQ(bus.endpoint(0x81).toggle, 0);
  ASSERT_EQ(vendor_write(bytes, 1), 1u);
  EXPECT_EQ(bus.in(0x81).toggle, 0);
  EXPECT_EQ(bus.endpoint(0x81).toggle, 1);

  accepted(halt(0x81, true));
  EXPECT_EQ(accepted(endpoint_status(0x81)), (Bytes{1, 0}));
  ASSERT_EQ(vendor_write(bytes, 3), 3u);
  EXPECT_EQ(bus.in(0x81).handshake, fake::Handshake::stall);
  EXPECT_EQ(bus.out(0x01, Bytes{9}), fake::Handshake::ack) << "only the halted endpoint stalls";

  accepted(halt(0x81, false));
  EXPECT_EQ(accepted(endpoint_status(0x81)), (Bytes{0, 0}));
  const fake::InPacket p = bus.in(0x81);
  EXPECT_EQ(p.handshake, fake::Handshake::ack);
  EXPECT_EQ(p.toggle, 0) << "clearing a halt resets the data toggle";
  EXPECT_EQ(p.bytes, (Bytes{1, 2, 3})) << "the transfer waiting behind the halt is delivered";
}

TEST_F(StandardRequests, ClearHaltResetsTheToggleOfAnEndpointThatWasNotHalted) {
  configure();
  EXPECT_EQ(bus.out(0x01, Bytes{1}), fake::Handshake::ack);
  EXPECT_EQ(bus.endpoint(0x01).toggle, 1);
  accepted(halt(0x01, false));
  EXPECT_EQ(bus.endpoint(0x01).toggle, 0);
}

TEST_F(StandardRequests, SetInterfaceResetsItsEndpointsAndGetInterfaceAnswersZero) {
  configure();
  accepted(halt(0x82, true));
  EXPECT_EQ(accepted(fake::setup_packet(kInInterface, request::get_interface, 0, 1, 1)), Bytes{0});
  accepted(fake::setup_packet(kOutInterface, request::set_interface, 0, 1, 0));
  EXPECT_EQ(accepted(endpoint_status(0x82)), (Bytes{0, 0}));
  EXPECT_FALSE(bus.endpoint(0x82).stalled);
  EXPECT_TRUE(stalled(fake::setup_packet(kOutInterface, request::set_interface, 1, 1, 0))) << "no alternate setting 1";
}

TEST_F(StandardRequests, SetConfigurationZeroClosesTheEndpointsAndABusResetForgetsAll) {
  configure();
  accepted(fake::setup_packet(kOutDevice, request::set_configuration, 0, 0, 0));
  EXPECT_FALSE(usbd_configured());
  EXPECT_FALSE(bus.endpoint(0x81).open);
  EXPECT_EQ(accepted(fake::setup_packet(kInDevice, request::get_configuration, 0, 0, 1)), Bytes{0});
  configure();
  bus.bus_reset();
  EXPECT_FALSE(usbd_configured());
  EXPECT_EQ(usbd_address(), 0);
  EXPECT_EQ(bus.device_address, 0);
}

TEST_F(StandardRequests, MalformedRequestsAreStalledAndChangeNothing) {
  configure();
  const std::array<std::uint8_t, 8> bad[] = {
      fake::setup_packet(kOutDevice, request::set_address, 200, 0, 0),                // address above 127
      fake::setup_packet(kOutDevice, request::set_address, 9, 0, 0x100),              // wLength on a no-data request
      fake::setup_packet(kOutDevice, request::set_configuration, 2, 0, 0),            // no configuration 2
      fake::setup_packet(kOutDevice, request::set_configuration, 0x101, 0, 0),        // high byte set
      get_descriptor(descriptor::string, 4, 255),                                     // no string 4
      get_descriptor(descriptor::string, 0xEE, 255),                                  // nor 0xEE (Microsoft OS)
      get_descriptor(descriptor::configuration, 1, 9),                                // one configuration only
      get_descriptor(descriptor::device, 1, 18),                                      // one device descriptor
      get_descriptor(0x99, 0, 255),                                                   // an unknown type
      fake::setup_packet(kOutDevice, request::get_descriptor, 0x0100, 0, 0),          // OUT direction
      fake::setup_packet(kInInterface, request::get_descriptor, 0x2200, 0, 25),       // no report descriptor on 0
      fake::setup_packet(kInInterface, request::get_descriptor, 0x2200, 0x0101, 25),  // interface 257
      fake::setup_packet(kInInterface, request::get_status, 0, 3, 2),                 // no interface 3
      endpoint_status(0x03),                                                          // no endpoint 3
      endpoint_status(0x0181),                                                        // high byte set
      halt(0x05, true),
      fake::setup_packet(kOutEndpoint, request::set_feature, 7, 0x81, 0),  // no feature 7
      fake::setup_packet(kOutDevice, request::set_feature, feature::device_remote_wakeup, 0, 0),
      fake::setup_packet(kOutDevice, request::set_feature, feature::test_mode, 0x0100, 0),
      fake::setup_packet(kOutDevice, request::set_descriptor, 0x0100, 0, 18),
      fake::setup_packet(kInVendorDevice, 0x42, 0, 0, 0xFFFF),                         // a vendor request
      fake::setup_packet(0x60, 0x01, 0, 0, 0),                                         // reserved type
      fake::setup_packet(0x83, request::get_status, 0, 0, 2),                          // recipient "other"
      fake::setup_packet(kOutClassInterface, request::hid_set_report, 0x0200, 1, 64),  // SET_REPORT: not here
      fake::setup_packet(kOutClassInterface, request::hid_set_idle, 0, 0, 0),          // HID request to interface 0
      fake::setup_packet(kOutClassInterface, request::hid_set_protocol, 0, 1, 0),      // no boot protocol
  };
  for (const auto& setup : bad) {
    const Bytes data(64, 0xAB);
    const fake::ControlResult r = bus.control(setup, (setup[0] & 0x80) ? std::span<const std::uint8_t>{} : data);
    EXPECT_TRUE(r.stalled) << "request " << int{setup[0]} << "/" << int{setup[1]} << " value " << (setup[2] | setup[3] << 8);
    EXPECT_EQ(r.problem, "");
  }
  EXPECT_TRUE(usbd_configured());
  EXPECT_EQ(bus.device_address, 7);
  EXPECT_EQ(accepted(endpoint_status(0x81)), (Bytes{0, 0}));
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 18)).size(), 18u);
}

TEST_F(StandardRequests, HidClassRequestsAnswerMinimally) {
  configure();
  const Bytes report = accepted(fake::setup_packet(kInClassInterface, request::hid_get_report, 0x0100, 1, 64));
  EXPECT_EQ(report, Bytes(64, 0)) << "an empty report: length byte 0";
  accepted(fake::setup_packet(kOutClassInterface, request::hid_set_idle, 0x7D00, 1, 0));
  EXPECT_EQ(accepted(fake::setup_packet(kInClassInterface, request::hid_get_idle, 0, 1, 1)), Bytes{0x7D});
  EXPECT_TRUE(stalled(fake::setup_packet(kInClassInterface, request::hid_get_report, 0x0300, 1, 64))) << "feature report";
}

TEST_F(StandardRequests, ANewSetupAbandonsATransferTheHostDidNotFinish) {
  bus.send_setup(get_descriptor(descriptor::configuration, 0, 64));
  EXPECT_EQ(bus.in(0x80).bytes.size(), 64u);  // the data went; the host never sent the status
  EXPECT_EQ(accepted(get_descriptor(descriptor::device, 0, 18)).size(), 18u);
}

}  // namespace
}  // namespace radbake::fw::usb::test
