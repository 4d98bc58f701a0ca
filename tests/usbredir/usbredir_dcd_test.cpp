// The emulator's controller driver (boards/emulator/usbredir_dcd.*) against a usb-redir guest in
// the same process: the device is announced as QEMU needs it, a Linux-like enumeration gets the
// stack's descriptors back, and the protocol's HELLO reaches the session over bulk and over HID
// and its HELLO_REPLY comes back; stalls, cancels and resets answer as usb-redir says.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/hid_report.h"
#include "radbake/protocol/messages.h"
#include "board/board_loop.h"
#include "radbake/usb_identity.h"
#include "session/session.h"
#include "transport/hid_reports.h"
#include "usb/descriptors.h"
#include "usb/hello_frames.h"
#include "usb/reset_interface.h"
#include "usb/usb_config.h"
#include "usb/usb_spec.h"
#include "usb/usbd.h"
#include "usb_link.h"
#include "usbredir/guest.h"
#include "usbredir_dcd.h"

namespace radbake::usbredir_test {
namespace {

using Bytes = std::vector<std::uint8_t>;
namespace usb = fw::usb;

constexpr std::uint16_t kPayload = 512;
constexpr std::uint32_t kSessionId = 0x5EED4321;
constexpr std::uint8_t kUniqueId[] = {0xE6, 0x61, 0x64, 0x08};
const usb::UsbIdentity kIdentity{"radbake emulator", usb::bcd_release(0, 1, 0), kUniqueId, sizeof kUniqueId};

constexpr std::uint8_t kInDevice = 0x80, kOutDevice = 0x00, kOutEndpoint = 0x02;

using usb_test::hello_frame;
using usb_test::hello_replies;

// The board's port with its waits counted: a turn that waits is one that found nothing to read.
struct CountingPort : emulator::UsbRedirPort {
  int waits = 0;
  void wait(fw::Session& s) {
    ++waits;
    UsbRedirPort::wait(s);
  }
};

// The board: the stack on the usb-redir controller driver, the session behind it, run by the
// boards' loop (as boards/emulator/main.cpp runs them, but never sleeping: the guest is in this
// thread), and the guest on the socketpair's other end.
class UsbredirDevice : public ::testing::Test {
 protected:
  alignas(8) std::uint8_t arena[4096];
  std::uint8_t receive[protocol::frame_wire_bytes(kPayload)];
  std::uint8_t scratch[kPayload + protocol::kFrameOverhead];
  std::uint8_t answer_buffer[protocol::frame_wire_bytes(kPayload)];
  fw::Session session;
  emulator::UsbLink link;
  int fds[2] = {-1, -1};
  CountingPort port{{link, -1, 0}};
  std::unique_ptr<Guest> guest;

  // One turn of the board's loop; the peer must still be there.
  void turn() {
    fw::board_loop_turn(session, port);
    ASSERT_FALSE(port.unplugged) << "the board saw the guest hang up";
  }

  void SetUp() override {
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
    emulator::usbredir_attach(fds[0]);
    port.connection = fds[0];
    usb::usbd_init(kIdentity);
    const fw::SessionIdentity id{"usbredir", 0, 1, 0, 0xB11D, protocol::LinkKind::usb_bulk, kSessionId};
    fw::session_init(session, id, {arena, sizeof arena, receive, scratch, answer_buffer, kPayload},
                     emulator::usb_link_writer(link));
    guest = std::make_unique<Guest>(fds[1]);
    settle();
    ASSERT_TRUE(guest->hello);
    ASSERT_TRUE(guest->connect.has_value()) << "the device was not announced";
  }
  void TearDown() override {
    guest.reset();
    emulator::usbredir_detach();  // closes fds[0]
    ::close(fds[1]);
  }

  // Both sides run until nothing moves for a few rounds (interrupt IN needs its 1 ms polls).
  void settle(int quiet_rounds_needed = 3) {
    int quiet = 0;
    for (int round = 0; round < 2000 && quiet < quiet_rounds_needed; ++round) {
      const auto before = progress();
      guest->exchange();
      turn();
      guest->exchange();
      if (emulator::usbredir_wait_ms() >= 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      quiet = progress() == before ? quiet + 1 : 0;
    }
  }
  std::size_t progress() const {
    return guest->controls.size() + guest->answers.size() + guest->configurations.size() + guest->receiving.size() +
           guest->interrupt_in.size() + (guest->connect ? 1 : 0);
  }

  ControlAnswer control(std::uint8_t type, std::uint8_t request, std::uint16_t value, std::uint16_t index, std::uint16_t length) {
    const std::uint64_t id = guest->control(type, request, value, index, length);
    settle();
    EXPECT_EQ(guest->controls.count(id), 1u) << "no answer to request " << int{request};
    return guest->controls[id];
  }
  Bytes descriptor(std::uint8_t type, std::uint8_t index, std::uint16_t length, std::uint16_t language = 0) {
    const ControlAnswer a = control(kInDevice, usb::request::get_descriptor, static_cast<std::uint16_t>(type << 8 | index),
                                    language, length);
    EXPECT_EQ(a.status, usb_redir_success);
    return a.data;
  }
  // Linux's order: the first 64 bytes of the device descriptor, a reset, the address (which
  // QEMU answers itself, so it never arrives), the descriptor again, the configuration, strings.
  void enumerate() {
    ASSERT_EQ(descriptor(usb::descriptor::device, 0, 64).size(), 18u);
    guest->reset();
    settle();
    ASSERT_EQ(descriptor(usb::descriptor::device, 0, 18).size(), 18u);
    const Bytes head = descriptor(usb::descriptor::configuration, 0, 9);
    ASSERT_EQ(head.size(), 9u);
    const std::uint16_t total = static_cast<std::uint16_t>(head[2] | head[3] << 8);
    ASSERT_EQ(descriptor(usb::descriptor::configuration, 0, total).size(), total);
    const std::uint64_t id = guest->set_configuration(1);
    settle();
    ASSERT_EQ(guest->configurations.count(id), 1u);
    EXPECT_EQ(guest->configurations[id].status, usb_redir_success);
    EXPECT_EQ(guest->configurations[id].configuration, 1);
    ASSERT_TRUE(usb::usbd_configured());
  }
  DataAnswer answer_to(std::uint64_t id) {
    EXPECT_EQ(guest->answers.count(id), 1u) << "no answer to data request " << id;
    return guest->answers[id];
  }
};

TEST_F(UsbredirDevice, AnnouncesAFullSpeedDeviceWithTheStacksInterfacesAndEndpoints) {
  EXPECT_EQ(guest->connect->speed, usb_redir_speed_full);
  EXPECT_EQ(guest->connect->vendor_id, kUsbVendorId);
  EXPECT_EQ(guest->connect->product_id, kUsbProductId);
  EXPECT_EQ(guest->connect->device_version_bcd, usb::bcd_release(0, 1, 0));
  ASSERT_TRUE(guest->interfaces.has_value());
  ASSERT_EQ(guest->interfaces->interface_count, 3u);
  EXPECT_EQ(guest->interfaces->interface[0], usb::config::kVendorInterface);
  EXPECT_EQ(guest->interfaces->interface_class[0], 0xFF);
  EXPECT_EQ(guest->interfaces->interface[1], usb::config::kHidInterface);
  EXPECT_EQ(guest->interfaces->interface_class[1], 0x03);
  EXPECT_EQ(guest->interfaces->interface[2], usb::config::kResetInterface);
  EXPECT_EQ(guest->interfaces->interface_class[2], 0xFF);
  EXPECT_EQ(guest->interfaces->interface_subclass[2], 0x00);
  EXPECT_EQ(guest->interfaces->interface_protocol[2], 0x01);
  ASSERT_TRUE(guest->endpoints.has_value());
  // usb-redir indexes endpoints OUT 0-15, IN 16-31.
  const auto& e = *guest->endpoints;
  EXPECT_EQ(e.type[0], usb_redir_type_control);
  EXPECT_EQ(e.type[16], usb_redir_type_control);
  EXPECT_EQ(e.type[1], usb_redir_type_bulk);
  EXPECT_EQ(e.type[17], usb_redir_type_bulk);
  EXPECT_EQ(e.type[2], usb_redir_type_interrupt);
  EXPECT_EQ(e.type[18], usb_redir_type_interrupt);
  EXPECT_EQ(e.type[3], usb_redir_type_invalid);
  for (int k : {1, 2, 17, 18}) EXPECT_EQ(e.max_packet_size[k], 64) << "endpoint index " << k;
  EXPECT_EQ(e.interface[1], usb::config::kVendorInterface);
  EXPECT_EQ(e.interface[18], usb::config::kHidInterface);
  EXPECT_EQ(e.interval[18], usb::config::kHidIntervalMs);
}

TEST_F(UsbredirDevice, ALinuxEnumerationGetsTheDescriptorsAndConfiguresTheDevice) {
  const Bytes device = descriptor(usb::descriptor::device, 0, 64);
  ASSERT_EQ(device.size(), 18u);  // shorter than asked: a short packet ends it
  EXPECT_EQ(device[0], 18);
  EXPECT_EQ(device[1], usb::descriptor::device);
  EXPECT_EQ(device[7], 64);  // bMaxPacketSize0
  EXPECT_EQ(device[8] | device[9] << 8, kUsbVendorId);
  EXPECT_EQ(device[10] | device[11] << 8, kUsbProductId);
  // Strings: the language list, and the serial number as the hex of the unique id.
  EXPECT_EQ(descriptor(usb::descriptor::string, 0, 255), (Bytes{4, usb::descriptor::string, 0x09, 0x04}));
  const Bytes serial = descriptor(usb::descriptor::string, device[16], 255, usb::kLanguageEnglishUs);
  std::string text;
  for (std::size_t k = 2; k + 1 < serial.size(); k += 2) text += static_cast<char>(serial[k]);
  EXPECT_EQ(text, "E6616408");
  // A full-speed-only device stalls the device qualifier; the next request works again.
  EXPECT_EQ(control(kInDevice, usb::request::get_descriptor, usb::descriptor::device_qualifier << 8, 0, 10).status,
            usb_redir_stall);
  enumerate();
}

TEST_F(UsbredirDevice, AHelloOnBulkOutGetsItsReplyOnBulkIn) {
  enumerate();
  const Bytes hello = hello_frame(7);
  const std::uint64_t out = guest->bulk_out(usb::config::kBulkOut, hello);
  const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);  // as usb_transport asks: 64 packets
  settle();
  const DataAnswer sent = answer_to(out);
  EXPECT_EQ(sent.status, usb_redir_success);
  EXPECT_EQ(sent.length, hello.size());
  const DataAnswer got = answer_to(in);
  EXPECT_EQ(got.status, usb_redir_success);
  EXPECT_EQ(got.length, got.data.size());
  const auto replies = hello_replies(got.data, 7);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].session, kSessionId);
  EXPECT_EQ(replies[0].link, protocol::LinkKind::usb_bulk);
  EXPECT_EQ(replies[0].max_payload, kPayload);
}

// picotool's reset interface over usb-redir: the emulator acknowledges a reboot into BOOTSEL,
// says on stderr that it cannot (no boot ROM), and carries on serving the session.
TEST_F(UsbredirDevice, TheResetRequestIsAcknowledgedReportedAndTheBoardCarriesOn) {
  enumerate();
  ::testing::internal::CaptureStderr();
  const ControlAnswer a = control(0x21, usb::kResetRequestBootsel, 0, usb::config::kResetInterface, 0);
  const std::string said = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(a.status, usb_redir_success);
  EXPECT_NE(said.find("reboot into BOOTSEL asked"), std::string::npos) << said;
  EXPECT_EQ(control(0x21, 0x03, 0, usb::config::kResetInterface, 0).status, usb_redir_stall) << "no request 3";
  const std::uint64_t out = guest->bulk_out(usb::config::kBulkOut, hello_frame(8));
  const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);
  settle();
  EXPECT_EQ(answer_to(out).status, usb_redir_success);
  EXPECT_EQ(hello_replies(answer_to(in).data, 8).size(), 1u) << "the session still answers";
}

// Only the guest's request is on the wire: the board's loop must take all of it before it first
// waits, though the stack's receive queue holds a fraction, or the board would sleep on the socket
// mid-frame.
TEST_F(UsbredirDevice, AnOutRequestLargerThanTheReceiveQueueGoesInBeforeTheBoardWaits) {
  enumerate();
  Bytes burst;
  for (std::uint16_t sequence = 1; burst.size() <= 2 * usb::config::kRxQueueBytes; ++sequence) {
    const Bytes frame = hello_frame(sequence);
    burst.insert(burst.end(), frame.begin(), frame.end());
  }
  const std::uint64_t out = guest->bulk_out(usb::config::kBulkOut, burst);
  guest->exchange();
  port.waits = 0;
  for (int k = 0; k < 1000 && port.waits == 0; ++k) turn();
  ASSERT_EQ(port.waits, 1);
  guest->exchange();
  const DataAnswer sent = answer_to(out);
  EXPECT_EQ(sent.status, usb_redir_success);
  EXPECT_EQ(sent.length, burst.size());
}

TEST_F(UsbredirDevice, AnInRequestWaitsForDataAndACancelAnswersIt) {
  enumerate();
  const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);
  settle();
  EXPECT_EQ(guest->answers.count(in), 0u) << "nothing to send: the request must wait (NAK), not end empty";
  guest->cancel(in);
  settle();
  EXPECT_EQ(answer_to(in).status, usb_redir_cancelled);
}

TEST_F(UsbredirDevice, AHaltedEndpointAnswersStallUntilTheHostClearsIt) {
  enumerate();
  const auto halt = [&](std::uint8_t request) {
    return control(kOutEndpoint, request, usb::feature::endpoint_halt, usb::config::kBulkIn, 0).status;
  };
  ASSERT_EQ(halt(usb::request::set_feature), usb_redir_success);
  guest->bulk_out(usb::config::kBulkOut, hello_frame(3));
  const std::uint64_t stalled = guest->bulk_in(usb::config::kBulkIn, 4096);
  settle();
  EXPECT_EQ(answer_to(stalled).status, usb_redir_stall);
  ASSERT_EQ(halt(usb::request::clear_feature), usb_redir_success);
  const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);
  settle();
  EXPECT_EQ(answer_to(in).status, usb_redir_success);
  EXPECT_EQ(hello_replies(answer_to(in).data, 3).size(), 1u) << "the reply queued while halted comes out after";
}

TEST_F(UsbredirDevice, AHelloInHidReportsGetsItsReplyInInterruptInReports) {
  enumerate();
  const std::uint64_t start = guest->start_interrupt_receiving(usb::config::kHidIn);
  std::vector<std::uint64_t> outs;
  for (const HidReport& report : split_into_reports(hello_frame(9)))
    outs.push_back(guest->interrupt_out(usb::config::kHidOut, report));
  settle(20);
  ASSERT_EQ(guest->receiving.count(start), 1u);
  EXPECT_EQ(guest->receiving[start].status, usb_redir_success);
  for (std::uint64_t id : outs) EXPECT_EQ(answer_to(id).status, usb_redir_success);
  JoinedStream joined;
  for (const DataAnswer& p : guest->interrupt_in) {
    EXPECT_EQ(p.status, usb_redir_success);
    EXPECT_EQ(p.data.size(), protocol::kHidReportBytes) << "every report is a whole 64 bytes";
    append_report(joined, p.data);
  }
  EXPECT_EQ(joined.malformed_reports, 0u);
  const auto replies = hello_replies(joined.bytes, 9);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].session, kSessionId);
  EXPECT_EQ(replies[0].link, protocol::LinkKind::usb_hid);
}

// One session serves both interfaces; its HELLO names the one the request came on. The same
// sequence number on the other interface is another host's request, not a retransmission: a
// reply from the cache would name the wrong link (`radbake devices` asks usb, then hid, each
// with sequence 1).
TEST_F(UsbredirDevice, HelloReportsTheInterfaceTheRequestCameOn) {
  enumerate();
  guest->start_interrupt_receiving(usb::config::kHidIn);
  const auto over_bulk = [&](std::uint16_t sequence) {
    guest->bulk_out(usb::config::kBulkOut, hello_frame(sequence));
    const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);
    settle();
    return hello_replies(answer_to(in).data, sequence);
  };
  const auto over_hid = [&](std::uint16_t sequence) {
    const std::size_t before = guest->interrupt_in.size();
    for (const HidReport& report : split_into_reports(hello_frame(sequence))) guest->interrupt_out(usb::config::kHidOut, report);
    settle(20);
    JoinedStream joined;
    for (std::size_t k = before; k < guest->interrupt_in.size(); ++k) append_report(joined, guest->interrupt_in[k].data);
    return hello_replies(joined.bytes, sequence);
  };
  for (const auto& [hid, expected] :
       {std::pair{false, protocol::LinkKind::usb_bulk}, std::pair{true, protocol::LinkKind::usb_hid},
        std::pair{false, protocol::LinkKind::usb_bulk}}) {
    const auto replies = hid ? over_hid(1) : over_bulk(1);
    ASSERT_EQ(replies.size(), 1u) << (hid ? "over hid" : "over bulk");
    EXPECT_EQ(replies[0].link, expected) << (hid ? "over hid" : "over bulk");
    EXPECT_EQ(replies[0].session, kSessionId) << "one session throughout";
  }
}

TEST_F(UsbredirDevice, AResetDeconfiguresAndCancelsWhatWasPending) {
  enumerate();
  const std::uint64_t in = guest->bulk_in(usb::config::kBulkIn, 4096);
  settle();
  guest->reset();
  settle();
  EXPECT_EQ(answer_to(in).status, usb_redir_cancelled);
  EXPECT_FALSE(usb::usbd_configured());
  const std::uint64_t refused = guest->bulk_in(usb::config::kBulkIn, 64);
  settle();
  EXPECT_EQ(answer_to(refused).status, usb_redir_inval) << "no bulk endpoint until configured again";
}

TEST_F(UsbredirDevice, TheDeviceSideNoticesThePeerHangingUp) {
  ::shutdown(fds[1], SHUT_RDWR);
  EXPECT_FALSE(emulator::usbredir_service());
}

}  // namespace
}  // namespace radbake::usbredir_test
