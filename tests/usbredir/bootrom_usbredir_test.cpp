// The emulator board's boot ROM (boards/emulator/bootrom_usbredir.*) against a usb-redir guest in
// the same process: it is announced as 2e8a:0003 with one vendor interface and its two bulk
// endpoints, answers its descriptors, runs PICOBOOT commands on the model (a READ's data as one
// transfer, a refusal as a stall with GET_COMMAND_STATUS saying why), and ends its service when
// REBOOT is acknowledged, when the model vanishes, and when the guest hangs up.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "bootrom_usbredir.h"
#include "flash/picoboot_commands.h"
#include "flash/picoboot_model.h"
#include "usbredir/guest.h"

namespace radbake::usbredir_test {
namespace {

using Bytes = std::vector<std::uint8_t>;
namespace picoboot = flash::picoboot;
using emulator::BootromExit;

constexpr std::uint8_t kOut = 0x03, kIn = 0x84;
constexpr char kSerial[] = "5242454D1234";

// The boot ROM served on its own thread (its service blocks, as in the emulator's main); the
// guest runs on the test's. The model is read only once the service has returned.
class BootromDevice : public ::testing::Test {
 protected:
  flash::PicobootModel model;
  int fds[2] = {-1, -1};
  std::unique_ptr<Guest> guest;
  std::thread rom;
  BootromExit exit = BootromExit::unplugged;
  std::atomic<bool> returned{false};  // set by the service's thread as it returns

  void SetUp() override {
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
    guest = std::make_unique<Guest>(fds[1]);
  }
  void start() {
    rom = std::thread([this] {
      exit = emulator::serve_bootrom(fds[0], model, kSerial);
      returned = true;
    });
    ASSERT_TRUE(exchange_until([&] { return guest->connect.has_value(); })) << "the boot ROM was not announced";
  }
  // Ends the service (if it still runs) by hanging up, and joins it.
  BootromExit finish() {
    if (fds[1] >= 0) ::close(fds[1]), fds[1] = -1;
    if (rom.joinable()) rom.join();
    return exit;
  }
  void TearDown() override {
    finish();
    guest.reset();
    ::close(fds[0]);
  }

  // Exchanges with the device until `done` holds (5 s at most: a device that never answers fails).
  template <class Done>
  bool exchange_until(Done done) {
    for (int round = 0; round < 5000; ++round) {
      guest->exchange();
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  DataAnswer data(std::uint64_t id) {
    EXPECT_TRUE(exchange_until([&] { return guest->answers.count(id) == 1; })) << "no answer to request " << id;
    return guest->answers[id];
  }
  ControlAnswer control(std::uint8_t type, std::uint8_t request, std::uint16_t value, std::uint16_t index, std::uint16_t length) {
    const std::uint64_t id = guest->control(type, request, value, index, length);
    EXPECT_TRUE(exchange_until([&] { return guest->controls.count(id) == 1; })) << "no answer to request " << int{request};
    return guest->controls[id];
  }
  // A command's 32 bytes on the OUT endpoint: the device takes them all.
  void command(const picoboot::Command& c, std::uint32_t token) {
    const auto bytes = picoboot::encode(c, token);
    const DataAnswer a = data(guest->bulk_out(kOut, bytes));
    EXPECT_EQ(a.status, usb_redir_success);
    EXPECT_EQ(a.length, picoboot::kCommandBytes);
  }
  // The acknowledgement of a command without IN data: a zero-length IN transfer.
  DataAnswer acknowledgement() { return data(guest->bulk_in(kIn, 64)); }
};

TEST_F(BootromDevice, IsAnnouncedAsTheBootRomWithItsPicobootInterfaceAndDescriptors) {
  start();
  ASSERT_TRUE(guest->interfaces && guest->endpoints);
  EXPECT_EQ(guest->connect->vendor_id, 0x2E8A);
  EXPECT_EQ(guest->connect->product_id, 0x0003);
  EXPECT_EQ(guest->connect->speed, usb_redir_speed_full);
  EXPECT_EQ(guest->interfaces->interface_count, 1u);
  EXPECT_EQ(guest->interfaces->interface_class[0], picoboot::kInterfaceClass);
  EXPECT_EQ(guest->interfaces->interface_protocol[0], picoboot::kInterfaceProtocol);
  EXPECT_EQ(guest->endpoints->type[kOut & 0x0F], usb_redir_type_bulk);
  EXPECT_EQ(guest->endpoints->type[16 + (kIn & 0x0F)], usb_redir_type_bulk);

  const ControlAnswer device = control(0x80, 6, 1 << 8, 0, 18);
  ASSERT_EQ(device.data.size(), 18u);
  EXPECT_EQ(device.data[8] | device.data[9] << 8, 0x2E8A);
  EXPECT_EQ(device.data[10] | device.data[11] << 8, 0x0003);
  const ControlAnswer head = control(0x80, 6, 2 << 8, 0, 9);  // a host asks for the head first
  ASSERT_EQ(head.data.size(), 9u);
  const ControlAnswer config = control(0x80, 6, 2 << 8, 0, static_cast<std::uint16_t>(head.data[2] | head.data[3] << 8));
  ASSERT_EQ(config.data.size(), 32u);
  EXPECT_EQ((Bytes{config.data[9 + 5], config.data[9 + 6], config.data[9 + 7]}), (Bytes{0xFF, 0x00, 0x00}));
  const ControlAnswer serial = control(0x80, 6, 3 << 8 | 3, 0x0409, 255);
  Bytes expected{2 + 2 * 12, 3};
  for (char c : std::string(kSerial)) expected.insert(expected.end(), {static_cast<std::uint8_t>(c), 0});
  EXPECT_EQ(serial.data, expected);
  EXPECT_EQ(control(0x80, 6, 7 << 8, 0, 10).status, usb_redir_stall) << "no such descriptor: a stall";
  EXPECT_EQ(data(guest->bulk_in(kIn, 3u << 20)).status, usb_redir_inval) << "an IN request larger than the flash";
  EXPECT_EQ(data(guest->bulk_in(0x81, 64)).status, usb_redir_inval) << "no such endpoint";
  EXPECT_EQ(finish(), BootromExit::unplugged);
}

TEST_F(BootromDevice, RunsPicobootCommandsOnTheModelAndEndsOnReboot) {
  start();
  command(picoboot::exclusive_access(true), 1);
  EXPECT_EQ(acknowledgement().status, usb_redir_success);
  command(picoboot::flash_erase(picoboot::kFlashBase, picoboot::kSectorBytes), 2);
  EXPECT_EQ(acknowledgement().length, 0u);
  Bytes page(picoboot::kPageBytes);
  for (std::size_t k = 0; k < page.size(); ++k) page[k] = static_cast<std::uint8_t>(k * 5 + 1);
  command(picoboot::write(picoboot::kFlashBase, picoboot::kPageBytes), 3);
  EXPECT_EQ(data(guest->bulk_out(kOut, page)).status, usb_redir_success);
  EXPECT_EQ(acknowledgement().status, usb_redir_success);
  // A READ's 256 bytes come as one transfer (four 64-byte packets), then a zero-length OUT ack.
  command(picoboot::read(picoboot::kFlashBase, picoboot::kPageBytes), 4);
  const DataAnswer back = data(guest->bulk_in(kIn, picoboot::kPageBytes));
  EXPECT_EQ(back.status, usb_redir_success);
  EXPECT_EQ(back.data, page);
  EXPECT_EQ(data(guest->bulk_out(kOut, {})).status, usb_redir_success);

  // A refused command: the acknowledgement stalls, the status says why, the reset clears it.
  command(picoboot::flash_erase(picoboot::kFlashBase + 256, picoboot::kSectorBytes), 5);
  EXPECT_EQ(acknowledgement().status, usb_redir_stall);
  const ControlAnswer status = control(0xC1, picoboot::kIfCmdStatus, 0, 0, picoboot::kStatusBytes);
  const auto decoded = picoboot::decode_status(status.data);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->token, 5u);
  EXPECT_EQ(decoded->status, static_cast<std::uint32_t>(picoboot::Status::bad_alignment));
  EXPECT_EQ(control(0x41, picoboot::kIfReset, 0, 0, 0).status, usb_redir_success);
  EXPECT_EQ(control(0x02, 1, 0, kIn, 0).status, usb_redir_success) << "CLEAR_FEATURE(ENDPOINT_HALT)";

  command(picoboot::reboot(0, picoboot::kSramEnd, 10), 6);
  EXPECT_EQ(acknowledgement().status, usb_redir_success);
  ASSERT_TRUE(exchange_until([&] { return returned.load(); })) << "REBOOT did not end the boot ROM's service";
  EXPECT_EQ(finish(), BootromExit::rebooted);
  EXPECT_TRUE(model.exclusive);
  EXPECT_EQ(model.reboot_delay_ms, 10u);
  EXPECT_TRUE(std::equal(page.begin(), page.end(), model.flash.begin()));
  EXPECT_EQ(model.flash[picoboot::kPageBytes], 0xFF) << "the rest of the erased sector";
}

TEST_F(BootromDevice, EndsWithoutAnsweringWhenTheModelVanishes) {
  model.vanish_after_writes = 0;  // gone at once
  start();
  const std::uint64_t id = guest->bulk_out(kOut, picoboot::encode(picoboot::exit_xip(), 1));
  ASSERT_TRUE(exchange_until([&] { return returned.load(); })) << "the vanished model did not end the service";
  EXPECT_EQ(finish(), BootromExit::vanished);
  EXPECT_EQ(guest->answers.count(id), 0u) << "a device that left the bus answers nothing";
}

}  // namespace
}  // namespace radbake::usbredir_test
