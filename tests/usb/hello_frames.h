// HELLO requests and HELLO_REPLYs as bytes on the wire, for the tests that carry the protocol
// through the USB stack (tests/usb on the fake controller, tests/usbredir over usb-redir).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/messages.h"

namespace radbake::usb_test {

// A HELLO for this protocol version, framed as the host frames it.
inline std::vector<std::uint8_t> hello_frame(std::uint16_t sequence) {
  std::uint8_t payload[2];
  protocol::encode_hello(protocol::kProtocolVersion, payload, sizeof payload);
  std::uint8_t scratch[sizeof payload + protocol::kFrameOverhead];
  std::vector<std::uint8_t> wire(protocol::frame_wire_bytes(sizeof payload));
  const protocol::FrameHeader h{static_cast<std::uint8_t>(protocol::MessageType::hello), 0, sequence, 0, sizeof payload};
  wire.resize(protocol::encode_frame(h, payload, scratch, sizeof scratch, wire.data(), wire.size()));
  return wire;
}

// What a byte stream decodes to: its HELLO_REPLYs in order, and whatever else it held.
struct DecodedReplies {
  std::vector<std::uint16_t> sequences;  // the request each reply answers
  std::vector<protocol::HelloReply> replies;
  int other_frames = 0;  // well-formed frames that are not a readable HELLO_REPLY
  int damaged = 0;       // frames the decoder refused: bad CRC, stuffing or length
};

inline DecodedReplies decode_hello_replies(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> buffer(protocol::frame_wire_bytes(1024));
  protocol::FrameDecoder decoder(buffer.data(), buffer.size());
  DecodedReplies out;
  for (std::uint8_t b : bytes) {
    const protocol::DecodeStatus status = decoder.feed(b);
    if (status == protocol::DecodeStatus::none) continue;
    if (status != protocol::DecodeStatus::frame) {
      ++out.damaged;
      continue;
    }
    const protocol::Frame& f = decoder.frame();
    protocol::HelloReply reply{};
    if (f.header.type != static_cast<std::uint8_t>(protocol::MessageType::hello_reply) ||
        !protocol::decode(f.payload, f.header.length, &reply)) {
      ++out.other_frames;
      continue;
    }
    out.sequences.push_back(f.header.sequence);
    out.replies.push_back(reply);
  }
  return out;
}

// The HELLO_REPLYs in `bytes` that answer `sequence`.
inline std::vector<protocol::HelloReply> hello_replies(std::span<const std::uint8_t> bytes, std::uint16_t sequence) {
  const DecodedReplies all = decode_hello_replies(bytes);
  std::vector<protocol::HelloReply> matching;
  for (std::size_t k = 0; k < all.replies.size(); ++k)
    if (all.sequences[k] == sequence) matching.push_back(all.replies[k]);
  return matching;
}

}  // namespace radbake::usb_test
