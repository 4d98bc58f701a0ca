// A halted endpoint recovered by clearing the halt, with the protocol's frames on it: the host
// halts a data endpoint (SET_FEATURE(ENDPOINT_HALT)) in the middle of a transfer that carries
// frames, every token on it then STALLs, and after CLEAR_FEATURE(ENDPOINT_HALT) the endpoint
// starts again at DATA0 and the rest of the transfer follows, so the frames arrive whole: the
// session reads every HELLO, and the host decodes every HELLO_REPLY, none damaged.
#include <gtest/gtest.h>

#include "transport/hid_reports.h"
#include "usb/hello_frames.h"
#include "usb/session_over_usb.h"
#include "usb/test_device.h"
#include "usb/usb_config.h"

namespace radbake::fw::usb::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint16_t kHellos = 5;
const std::vector<std::uint16_t> kSequences = {1, 2, 3, 4, 5};

// HELLOs 1..5 back to back: longer than a packet, so one of them straddles the first packet's end.
Bytes hellos() {
  Bytes burst;
  for (std::uint16_t sequence = 1; sequence <= kHellos; ++sequence) {
    const Bytes frame = usb_test::hello_frame(sequence);
    burst.insert(burst.end(), frame.begin(), frame.end());
  }
  return burst;
}

// Where `bytes` is cut at `at`: true when a frame is under way there (the last byte before the
// cut is not a frame's closing zero).
bool cuts_a_frame(const Bytes& bytes, std::size_t at) { return at > 0 && at < bytes.size() && bytes[at - 1] != 0; }

class HaltedMidTransfer : public UsbDevice {
 protected:
  // Halts `endpoint`, checks that its tokens STALL and that GET_STATUS says so, then clears the
  // halt and checks the toggle went back to DATA0. `token` is one IN or OUT token on it.
  template <typename Token>
  void halt_then_clear(std::uint8_t endpoint, Token token) {
    accepted(fake::setup_packet(kOutEndpoint, request::set_feature, feature::endpoint_halt, endpoint, 0));
    EXPECT_EQ(accepted(fake::setup_packet(kInEndpoint, request::get_status, 0, endpoint, 2)), (Bytes{1, 0}));
    EXPECT_EQ(token(), fake::Handshake::stall);
    EXPECT_EQ(token(), fake::Handshake::stall) << "a halt holds until the host clears it";
    accepted(fake::setup_packet(kOutEndpoint, request::clear_feature, feature::endpoint_halt, endpoint, 0));
    EXPECT_EQ(accepted(fake::setup_packet(kInEndpoint, request::get_status, 0, endpoint, 2)), (Bytes{0, 0}));
    EXPECT_EQ(bus.endpoint(endpoint).toggle, 0) << "clearing the halt resets the data toggle";
  }

  // IN packets until a NAK; each packet's toggle must alternate from `first_toggle`.
  Bytes drain_in(std::uint8_t endpoint, std::uint8_t first_toggle) {
    Bytes bytes;
    std::uint8_t toggle = first_toggle;
    for (int packets = 0; packets < 1000; ++packets) {
      const fake::InPacket p = bus.in(endpoint);
      if (p.handshake != fake::Handshake::ack) break;
      EXPECT_EQ(p.toggle, toggle) << "packet " << packets << " after the halt was cleared";
      toggle ^= 1;
      bytes.insert(bytes.end(), p.bytes.begin(), p.bytes.end());
    }
    return bytes;
  }

  void expect_every_reply(const Bytes& stream, protocol::LinkKind link) {
    const usb_test::DecodedReplies decoded = usb_test::decode_hello_replies(stream);
    EXPECT_EQ(decoded.damaged, 0);
    EXPECT_EQ(decoded.other_frames, 0);
    EXPECT_EQ(decoded.sequences, kSequences);
    for (const protocol::HelloReply& r : decoded.replies) {
      EXPECT_EQ(r.session, kSessionId);
      EXPECT_EQ(r.link, link);
    }
  }
};

TEST_F(HaltedMidTransfer, BulkOutHaltedMidFrameTakesTheRestAfterClearHalt) {
  configure();
  SessionOverUsb board(false);
  const Bytes burst = hellos();
  const std::size_t packet = config::kMaxPacket;
  ASSERT_TRUE(cuts_a_frame(burst, packet));
  const std::span<const std::uint8_t> first(burst.data(), packet), rest(burst.data() + packet, burst.size() - packet);
  ASSERT_EQ(bus.out(config::kBulkOut, first), fake::Handshake::ack);
  halt_then_clear(config::kBulkOut, [&] { return bus.out(config::kBulkOut, rest); });
  // The host resends the packet the stall refused, as DATA0.
  ASSERT_EQ(bus.out(config::kBulkOut, rest), fake::Handshake::ack);
  board.pump();
  expect_every_reply(drain_in(config::kBulkIn, 0), protocol::LinkKind::usb_bulk);
}

TEST_F(HaltedMidTransfer, BulkInHaltedMidFrameSendsTheRestAfterClearHalt) {
  configure();
  SessionOverUsb board(false);
  ASSERT_TRUE(bus.write_packets(config::kBulkOut, hellos()));
  board.pump();
  // The first reply goes out as its own transfer (it was queued alone), then the first full
  // packet of the transfer holding the other four (DATA0, DATA1); then the host halts the endpoint.
  Bytes received;
  for (std::uint8_t toggle : {0, 1}) {
    const fake::InPacket p = bus.in(config::kBulkIn);
    ASSERT_EQ(p.handshake, fake::Handshake::ack);
    EXPECT_EQ(p.toggle, toggle);
    received.insert(received.end(), p.bytes.begin(), p.bytes.end());
  }
  ASSERT_TRUE(bus.endpoint(config::kBulkIn).armed) << "the halt must fall inside a transfer";
  ASSERT_NE(received.back(), 0) << "the halt must fall inside a reply";
  halt_then_clear(config::kBulkIn, [&] { return bus.in(config::kBulkIn).handshake; });
  const Bytes rest = drain_in(config::kBulkIn, 0);
  ASSERT_FALSE(rest.empty());
  received.insert(received.end(), rest.begin(), rest.end());
  expect_every_reply(received, protocol::LinkKind::usb_bulk);
}

TEST_F(HaltedMidTransfer, HidOutHaltedBetweenReportsOfAFrameTakesTheRestAfterClearHalt) {
  configure();
  SessionOverUsb board(true);
  const std::vector<radbake::HidReport> reports = radbake::split_into_reports(hellos());
  ASSERT_GE(reports.size(), 2u);
  ASSERT_EQ(bus.out(config::kHidOut, reports[0]), fake::Handshake::ack);
  halt_then_clear(config::kHidOut, [&] { return bus.out(config::kHidOut, reports[1]); });
  for (std::size_t k = 1; k < reports.size(); ++k) ASSERT_EQ(bus.out(config::kHidOut, reports[k]), fake::Handshake::ack);
  board.pump();
  radbake::JoinedStream joined;
  for (int n = 0; n < 1000; ++n) {
    const fake::InPacket p = bus.in(config::kHidIn);
    if (p.handshake != fake::Handshake::ack) break;
    radbake::append_report(joined, p.bytes);
  }
  EXPECT_EQ(joined.malformed_reports, 0u);
  expect_every_reply(joined.bytes, protocol::LinkKind::usb_hid);
}

TEST_F(HaltedMidTransfer, HidInHaltedBetweenReportsOfAFrameSendsTheRestAfterClearHalt) {
  configure();
  SessionOverUsb board(true);
  for (const radbake::HidReport& report : radbake::split_into_reports(hellos()))
    ASSERT_EQ(bus.out(config::kHidOut, report), fake::Handshake::ack);
  board.pump();
  // Reports go out until one ends inside a reply (the first carries the first reply alone:
  // it was queued by itself); then the host halts the endpoint.
  radbake::JoinedStream joined;
  for (int reports = 0; reports < 3 && (joined.bytes.empty() || joined.bytes.back() == 0); ++reports) {
    const fake::InPacket p = bus.in(config::kHidIn);
    ASSERT_EQ(p.handshake, fake::Handshake::ack);
    radbake::append_report(joined, p.bytes);
  }
  ASSERT_NE(joined.bytes.back(), 0) << "the halt must fall inside a reply";
  halt_then_clear(config::kHidIn, [&] { return bus.in(config::kHidIn).handshake; });
  const Bytes rest = drain_in(config::kHidIn, 0);
  ASSERT_EQ(rest.size() % protocol::kHidReportBytes, 0u) << "whole reports only";
  for (std::size_t at = 0; at < rest.size(); at += protocol::kHidReportBytes)
    radbake::append_report(joined, std::span<const std::uint8_t>(rest.data() + at, protocol::kHidReportBytes));
  EXPECT_EQ(joined.malformed_reports, 0u);
  expect_every_reply(joined.bytes, protocol::LinkKind::usb_hid);
}

}  // namespace
}  // namespace radbake::fw::usb::test
