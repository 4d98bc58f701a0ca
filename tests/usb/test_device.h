// The device under test: the stack brought up on the fake controller with a fixed identity, and
// the requests a host sends, by name.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "usb/descriptors.h"
#include "usb/fake_dcd.h"
#include "usb/usb_spec.h"
#include "usb/usbd.h"

namespace radbake::fw::usb::test {

inline constexpr std::uint8_t kUniqueId[] = {0xE6, 0x61, 0x64, 0x08, 0x43, 0x2A, 0x19, 0x2F};
inline const UsbIdentity kIdentity{"radbake emulator", bcd_release(0, 1, 0), kUniqueId, sizeof kUniqueId};

// bmRequestType values: direction, type, recipient.
inline constexpr std::uint8_t kInDevice = 0x80, kOutDevice = 0x00, kInInterface = 0x81, kOutInterface = 0x01, kInEndpoint = 0x82,
                              kOutEndpoint = 0x02, kInClassInterface = 0xA1, kOutClassInterface = 0x21, kInVendorDevice = 0xC0;

inline std::array<std::uint8_t, 8> get_descriptor(std::uint8_t type, std::uint8_t index, std::uint16_t length,
                                                  std::uint16_t language = 0) {
  return fake::setup_packet(kInDevice, request::get_descriptor, static_cast<std::uint16_t>(type << 8 | index), language, length);
}

// A fresh stack on a fresh controller, reset by the host.
class UsbDevice : public ::testing::Test {
 protected:
  fake::FakeController& bus = fake::controller();

  void SetUp() override {
    usbd_init(kIdentity);
    ASSERT_TRUE(bus.connected);
    bus.bus_reset();
  }
  void TearDown() override { EXPECT_EQ(bus.refused_xfers, 0) << "the stack started a transfer the controller refused"; }

  // A request that must be accepted: its data stage (empty for none).
  std::vector<std::uint8_t> accepted(const std::array<std::uint8_t, 8>& setup) {
    const fake::ControlResult r = bus.control(setup);
    EXPECT_FALSE(r.stalled);
    EXPECT_EQ(r.problem, "");
    return r.data;
  }
  bool stalled(const std::array<std::uint8_t, 8>& setup) {
    const fake::ControlResult r = bus.control(setup);
    EXPECT_EQ(r.problem, "");
    return r.stalled;
  }
  void configure() {
    accepted(fake::setup_packet(kOutDevice, request::set_address, 7, 0, 0));
    accepted(fake::setup_packet(kOutDevice, request::set_configuration, 1, 0, 0));
    ASSERT_TRUE(usbd_configured());
  }
};

}  // namespace radbake::fw::usb::test
