// picotool's reset interface (firmware/usb/reset_interface.h): its requests reach the board's
// hook with the right flag, only once their status stage is over; anything else is stalled and
// reaches nothing.
#include <gtest/gtest.h>

#include <vector>

#include "usb/reset_interface.h"
#include "usb/test_device.h"
#include "usb/usb_config.h"

namespace {

struct RebootCall {
  bool to_bootsel;
  std::uint8_t disable_mask;
  friend bool operator==(const RebootCall&, const RebootCall&) = default;
};
std::vector<RebootCall> g_reboots;

}  // namespace

// The board hook, for the stack under test: records each call.
void radbake::fw::board_reboot(bool to_bootsel, std::uint8_t disable_mask) { g_reboots.push_back({to_bootsel, disable_mask}); }

namespace radbake::fw::usb::test {
namespace {

class ResetInterface : public UsbDevice {
 protected:
  void SetUp() override {
    g_reboots.clear();
    UsbDevice::SetUp();
  }
  static std::array<std::uint8_t, 8> reset_request(std::uint8_t request, std::uint16_t value,
                                                   std::uint16_t interface = config::kResetInterface) {
    return fake::setup_packet(kOutClassInterface, request, value, interface, 0);
  }
};

TEST_F(ResetInterface, BootselRequestReachesTheBoardAfterItsStatusStage) {
  configure();
  const auto setup = reset_request(kResetRequestBootsel, 0);
  bus.send_setup(setup);
  EXPECT_TRUE(g_reboots.empty()) << "rebooted before the host saw the request accepted";
  const fake::ControlResult r = bus.finish_control(setup);
  EXPECT_FALSE(r.stalled);
  EXPECT_EQ(r.problem, "");
  EXPECT_EQ(g_reboots, (std::vector<RebootCall>{{true, 0}}));
}

TEST_F(ResetInterface, BootselPassesTheInterfacesToDisable) {
  configure();
  accepted(reset_request(kResetRequestBootsel, 0x01));  // picotool's "no mass storage"
  EXPECT_EQ(g_reboots, (std::vector<RebootCall>{{true, 1}}));
}

TEST_F(ResetInterface, FlashRebootRequestReachesTheBoardAsAPlainReboot) {
  configure();
  accepted(reset_request(kResetRequestFlash, 0));
  EXPECT_EQ(g_reboots, (std::vector<RebootCall>{{false, 0}}));
}

TEST_F(ResetInterface, AStandardRequestToTheInterfaceIsAnsweredAndRebootsNothing) {
  configure();
  EXPECT_EQ(accepted(fake::setup_packet(kInInterface, request::get_status, 0, config::kResetInterface, 2)),
            (std::vector<std::uint8_t>{0, 0}));
  EXPECT_TRUE(g_reboots.empty());
}

TEST_F(ResetInterface, BadRequestsAreStalledAndRebootNothing) {
  const std::array<std::uint8_t, 8> bad[] = {
      reset_request(0x03, 0),                                                                       // no request 3
      reset_request(0x00, 0),                                                                       // nor 0
      reset_request(kResetRequestBootsel, 0x0100),                                                  // an activity LED: none here
      reset_request(kResetRequestFlash, 1),                                                         // a value on a plain reboot
      reset_request(kResetRequestBootsel, 0, config::kHidInterface),                                // to the HID interface
      reset_request(kResetRequestBootsel, 0, config::kVendorInterface),                             // to the bulk interface
      fake::setup_packet(kInClassInterface, kResetRequestBootsel, 0, config::kResetInterface, 1),   // IN
      fake::setup_packet(kOutClassInterface, kResetRequestBootsel, 0, config::kResetInterface, 4),  // a data stage
      fake::setup_packet(0x41, kResetRequestBootsel, 0, config::kResetInterface, 0),                // vendor type, not class
  };
  configure();
  for (const auto& setup : bad) {
    const std::vector<std::uint8_t> data(4, 0);
    const fake::ControlResult r = bus.control(setup, (setup[0] & 0x80) ? std::span<const std::uint8_t>{} : data);
    EXPECT_TRUE(r.stalled) << "request " << int{setup[0]} << "/" << int{setup[1]} << " value " << (setup[2] | setup[3] << 8);
    EXPECT_EQ(r.problem, "");
  }
  EXPECT_TRUE(g_reboots.empty());
  // EP0 works again, and a good request still reboots.
  accepted(reset_request(kResetRequestBootsel, 0));
  EXPECT_EQ(g_reboots.size(), 1u);
}

TEST_F(ResetInterface, IsRefusedBeforeConfiguration) {
  EXPECT_TRUE(stalled(reset_request(kResetRequestBootsel, 0)));
  EXPECT_TRUE(g_reboots.empty());
}

TEST_F(ResetInterface, ABusResetBeforeTheStatusStageCancelsTheReboot) {
  configure();
  bus.send_setup(reset_request(kResetRequestBootsel, 0));
  bus.bus_reset();
  configure();
  accepted(fake::setup_packet(kInDevice, request::get_status, 0, 0, 2));
  EXPECT_TRUE(g_reboots.empty()) << "a request the host never saw accepted was carried out";
}

}  // namespace
}  // namespace radbake::fw::usb::test
