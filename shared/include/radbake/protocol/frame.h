// Frames: what crosses the link, on a byte stream (UART, pipe, TCP) and on a packet stream (USB
// bulk, HID reports) alike.
//
//   on the wire:  COBS( header | payload | crc32 ) 0x00
//   header (10 bytes, little-endian):
//     u8  type      MessageType (messages.h)
//     u8  flags     kFlagUnsequenced on answers to frames whose header could not be trusted
//     u16 sequence  chosen by the host per request, echoed by the target's answer
//     u32 session   the target's session id from the handshake (0 in the first HELLO)
//     u16 length    payload bytes
//   crc32 over header and payload (crc32.h)
//
// A frame is refused — and answered, never acted on — if its COBS is malformed, it is too long,
// its CRC is wrong, or its length field disagrees with what arrived.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "radbake/protocol/cobs.h"

namespace radbake::protocol {

inline constexpr size_t kFrameHeaderBytes = 10;
inline constexpr size_t kFrameCrcBytes = 4;
inline constexpr size_t kFrameOverhead = kFrameHeaderBytes + kFrameCrcBytes;
inline constexpr uint8_t kFlagUnsequenced = 0x01;

// Bytes of link buffer a frame of `payload` bytes needs, COBS and delimiter included.
constexpr size_t frame_wire_bytes(size_t payload) { return cobs_max_encoded(payload + kFrameOverhead) + 1; }

struct FrameHeader {
  uint8_t type;
  uint8_t flags;
  uint16_t sequence;
  uint32_t session;
  uint16_t length;
};

struct Frame {
  FrameHeader header;
  const uint8_t* payload;  // header.length bytes, valid until the decoder is fed again
};

// Encodes a whole frame, delimiter included, into out. Returns its length, 0 if it does not fit.
// `scratch` holds the unencoded frame: at least payload_length + kFrameOverhead bytes.
size_t encode_frame(const FrameHeader& header, const uint8_t* payload, uint8_t* scratch, size_t scratch_bytes, uint8_t* out,
                    size_t out_bytes);

enum class DecodeStatus : uint8_t {
  none,      // nothing complete yet
  frame,     // a valid frame: see frame()
  bad_cobs,  // malformed stuffing
  too_long,  // more bytes than the buffer holds before a delimiter
  bad_crc,
  bad_length,  // shorter than a header, or the length field disagrees
};

// Byte-at-a-time decoder over a caller's buffer (static on a target). Empty frames (two zeros in
// a row) are ignored: a sender may flush with a zero to resynchronise the receiver.
class FrameDecoder {
 public:
  FrameDecoder(uint8_t* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) {}
  DecodeStatus feed(uint8_t byte);
  const Frame& frame() const { return frame_; }
  // What the last refused frame's header said, if enough of it survived to read (for answering).
  bool refused_header(FrameHeader* out) const;

 private:
  DecodeStatus finish();
  uint8_t* buffer_;
  size_t capacity_;
  size_t fill_ = 0;
  bool overflow_ = false;
  size_t decoded_ = 0;  // bytes of the last decoded frame
  Frame frame_{};
};

}  // namespace radbake::protocol
