#include "radbake/protocol/frame.h"

#include "radbake/protocol/crc32.h"
#include "radbake/protocol/wire.h"

namespace radbake::protocol {
namespace {

void write_header(const FrameHeader& h, uint8_t* out) {
  WireWriter w(out, kFrameHeaderBytes);
  w.u8(h.type);
  w.u8(h.flags);
  w.u16(h.sequence);
  w.u32(h.session);
  w.u16(h.length);
}

FrameHeader read_header(const uint8_t* in) {
  WireReader r(in, kFrameHeaderBytes);
  FrameHeader h{};
  h.type = r.u8();
  h.flags = r.u8();
  h.sequence = r.u16();
  h.session = r.u32();
  h.length = r.u16();
  return h;
}

}  // namespace

size_t encode_frame(const FrameHeader& header, const uint8_t* payload, uint8_t* scratch, size_t scratch_bytes, uint8_t* out,
                    size_t out_bytes) {
  const size_t raw = header.length + kFrameOverhead;
  if (scratch_bytes < raw || out_bytes < frame_wire_bytes(header.length)) return 0;
  write_header(header, scratch);
  for (size_t k = 0; k < header.length; ++k) scratch[kFrameHeaderBytes + k] = payload[k];
  const uint32_t crc = crc32(scratch, kFrameHeaderBytes + header.length);
  WireWriter tail(scratch + kFrameHeaderBytes + header.length, kFrameCrcBytes);
  tail.u32(crc);
  const size_t encoded = cobs_encode(scratch, raw, out, out_bytes - 1);
  if (encoded == 0) return 0;
  out[encoded] = 0;
  return encoded + 1;
}

DecodeStatus FrameDecoder::feed(uint8_t byte) {
  if (byte == 0) return finish();
  if (fill_ == capacity_) {
    overflow_ = true;  // keep swallowing until the delimiter, then refuse the whole frame
    return DecodeStatus::none;
  }
  buffer_[fill_++] = byte;
  return DecodeStatus::none;
}

DecodeStatus FrameDecoder::finish() {
  const size_t encoded = fill_;
  const bool overflow = overflow_;
  fill_ = 0;
  overflow_ = false;
  decoded_ = 0;
  if (overflow) return DecodeStatus::too_long;
  if (encoded == 0) return DecodeStatus::none;
  const size_t n = cobs_decode(buffer_, encoded, buffer_, capacity_);
  if (n == 0) return DecodeStatus::bad_cobs;
  decoded_ = n;
  if (n < kFrameOverhead) return DecodeStatus::bad_length;
  const uint32_t crc = crc32(buffer_, n - kFrameCrcBytes);
  WireReader tail(buffer_ + n - kFrameCrcBytes, kFrameCrcBytes);
  if (tail.u32() != crc) return DecodeStatus::bad_crc;
  const FrameHeader h = read_header(buffer_);
  if (h.length != n - kFrameOverhead) return DecodeStatus::bad_length;
  frame_ = Frame{h, buffer_ + kFrameHeaderBytes};
  return DecodeStatus::frame;
}

bool FrameDecoder::refused_header(FrameHeader* out) const {
  if (decoded_ < kFrameHeaderBytes) return false;
  *out = read_header(buffer_);
  return true;
}

}  // namespace radbake::protocol
