// The protocol's frames through the stack: a HELLO sent as the host sends it (bulk packets, or
// HID reports made by the host's own hid_reports code) reaches the session, and its HELLO_REPLY
// comes back out; transfer ends, flow control and malformed reports on the way.
#include <gtest/gtest.h>

#include "transport/hid_reports.h"
#include "usb/hello_frames.h"
#include "usb/hid_class.h"
#include "usb/session_over_usb.h"
#include "usb/test_device.h"
#include "usb/usb_config.h"
#include "usb/vendor_class.h"

namespace radbake::fw::usb::test {
namespace {

using Bytes = std::vector<std::uint8_t>;
using usb_test::hello_frame;

// The one frame in `bytes`, checked to be a HELLO_REPLY to `sequence`.
protocol::HelloReply hello_reply_in(const Bytes& bytes, std::uint16_t sequence) {
  const usb_test::DecodedReplies decoded = usb_test::decode_hello_replies(bytes);
  EXPECT_EQ(decoded.damaged + decoded.other_frames, 0);
  EXPECT_EQ(decoded.sequences, std::vector<std::uint16_t>{sequence});
  return decoded.replies.empty() ? protocol::HelloReply{} : decoded.replies.front();
}

using Link = UsbDevice;

TEST_F(Link, BulkHelloComesBackAsHelloReply) {
  configure();
  SessionOverUsb board(false);
  ASSERT_TRUE(bus.write_packets(config::kBulkOut, hello_frame(41)));
  board.pump();
  std::vector<std::size_t> sizes;
  const Bytes answer = bus.read_transfer(config::kBulkIn, &sizes);
  const protocol::HelloReply reply = hello_reply_in(answer, 41);
  EXPECT_EQ(std::string(reply.target_name), "usbtest");
  EXPECT_EQ(reply.link, protocol::LinkKind::usb_bulk);
  EXPECT_EQ(reply.session, kSessionId);
  EXPECT_EQ(reply.protocol_version, protocol::kProtocolVersion);
  EXPECT_EQ(reply.max_payload, kSessionPayload);
  EXPECT_LT(sizes.back(), 64u) << "the transfer ends with a short packet";
  EXPECT_EQ(bus.in(config::kBulkIn).handshake, fake::Handshake::nak) << "nothing more to send";
}

TEST_F(Link, HidHelloComesBackAsHelloReplyInTheHostsReportFraming) {
  configure();
  SessionOverUsb board(true);
  for (const radbake::HidReport& report : radbake::split_into_reports(hello_frame(9)))
    ASSERT_EQ(bus.out(config::kHidOut, report), fake::Handshake::ack);
  board.pump();
  radbake::JoinedStream joined;
  for (int reports = 0; reports < 100; ++reports) {
    const fake::InPacket p = bus.in(config::kHidIn);
    if (p.handshake != fake::Handshake::ack) break;
    EXPECT_EQ(p.bytes.size(), 64u) << "every report is a whole 64 bytes";
    radbake::append_report(joined, p.bytes);
  }
  EXPECT_EQ(joined.malformed_reports, 0u);
  const protocol::HelloReply reply = hello_reply_in(joined.bytes, 9);
  EXPECT_EQ(reply.link, protocol::LinkKind::usb_hid);
  EXPECT_EQ(reply.session, kSessionId);
}

TEST_F(Link, ATransferOfWholePacketsEndsWithAZeroLengthPacket) {
  configure();
  Bytes bytes(128);
  for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<std::uint8_t>(k);
  ASSERT_EQ(vendor_write(bytes.data(), bytes.size()), bytes.size());
  std::vector<std::size_t> sizes;
  EXPECT_EQ(bus.read_transfer(config::kBulkIn, &sizes), bytes);
  EXPECT_EQ(sizes, (std::vector<std::size_t>{64, 64, 0}));
  // More than one chunk: the zero-length packet comes only at the very end.
  const Bytes big(config::kBulkInChunk + 64, 0x5A);
  ASSERT_EQ(vendor_write(big.data(), big.size()), big.size());
  sizes.clear();
  EXPECT_EQ(bus.read_transfer(config::kBulkIn, &sizes), big);
  EXPECT_EQ(sizes.size(), big.size() / 64 + 1);
  EXPECT_EQ(sizes.back(), 0u);
}

TEST_F(Link, BulkOutIsRefusedWithNakWhileTheReceiveQueueIsFullAndResumesWhenRead) {
  configure();
  const Bytes packet(64, 0x11);
  std::size_t accepted_packets = 0;
  while (accepted_packets < 1000 && bus.out(config::kBulkOut, packet) == fake::Handshake::ack) ++accepted_packets;
  EXPECT_EQ(accepted_packets, config::kRxQueueBytes / 64);
  std::uint8_t sink[64];
  EXPECT_EQ(vendor_read(sink, sizeof sink), 64u);
  EXPECT_EQ(bus.out(config::kBulkOut, packet), fake::Handshake::ack);
  EXPECT_EQ(bus.out(config::kBulkOut, packet), fake::Handshake::nak);
}

TEST_F(Link, MalformedHidReportsAreDroppedAndCountedAndEmptyOnesSkipped) {
  configure();
  const std::uint32_t before = hid_malformed_reports();
  Bytes too_long(64, 0);
  too_long[0] = 64;
  Bytes empty(64, 0);
  Bytes truncated = {10, 1, 2, 3};  // claims 10 bytes, carries 3
  Bytes good(64, 0);
  good[0] = 2, good[1] = 0xAA, good[2] = 0xBB;
  for (const Bytes* r : {&too_long, &empty, &truncated, &good}) EXPECT_EQ(bus.out(config::kHidOut, *r), fake::Handshake::ack);
  EXPECT_EQ(hid_malformed_reports() - before, 2u);
  std::uint8_t out[8];
  ASSERT_EQ(hid_read(out, sizeof out), 2u);
  EXPECT_EQ(out[0], 0xAA);
  EXPECT_EQ(out[1], 0xBB);
}

TEST_F(Link, NothingMovesBeforeConfiguration) {
  EXPECT_EQ(bus.out(config::kBulkOut, Bytes{1}), fake::Handshake::nak);
  const std::uint8_t bytes[3] = {7, 8, 9};
  const std::uint32_t dropped = vendor_dropped_bytes();
  EXPECT_EQ(vendor_write(bytes, sizeof bytes), 0u) << "no host to send to";
  EXPECT_EQ(hid_write(bytes, sizeof bytes), 0u);
  EXPECT_EQ(vendor_dropped_bytes() - dropped, 3u);
  configure();
  EXPECT_EQ(bus.read_transfer(config::kBulkIn), Bytes{}) << "nothing stale comes out after configuration";
  EXPECT_EQ(vendor_write(bytes, sizeof bytes), 3u);
  EXPECT_EQ(bus.read_transfer(config::kBulkIn), (Bytes{7, 8, 9}));
}

TEST_F(Link, AfterABusResetMidAnswerTheNextConfigurationStartsClean) {
  configure();
  SessionOverUsb board(false);
  ASSERT_TRUE(bus.write_packets(config::kBulkOut, hello_frame(1)));
  board.pump();
  EXPECT_EQ(bus.in(config::kBulkIn).handshake, fake::Handshake::ack);  // part of the answer, then unplugged
  bus.bus_reset();
  EXPECT_FALSE(usbd_configured());
  configure();
  EXPECT_EQ(bus.in(config::kBulkIn).handshake, fake::Handshake::nak) << "the old answer's rest is gone";
  ASSERT_TRUE(bus.write_packets(config::kBulkOut, hello_frame(2)));
  board.pump();
  EXPECT_EQ(hello_reply_in(bus.read_transfer(config::kBulkIn), 2).session, kSessionId);
}

}  // namespace
}  // namespace radbake::fw::usb::test
