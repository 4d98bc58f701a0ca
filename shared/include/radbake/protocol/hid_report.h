// How the byte stream (the frames of frame.h) rides in HID reports, on the device and on the host
// alike: 64-byte reports (one full-speed interrupt packet), byte 0 the number of stream bytes in
// the report (1..63), bytes 1..63 those bytes, the rest zero. A report saying 0 carries nothing
// (padding, keep-alive) and is skipped; one saying more than 63, or more than arrived, is
// malformed: it is dropped and counted, and the protocol's framing and retransmission recover the
// lost bytes.
//
// This is the report as the device sends and receives it. hidapi's write needs a report-ID byte
// in front (0, the device has no numbered reports); that belongs to the host's transport, not here.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::protocol {

inline constexpr size_t kHidReportBytes = 64;
inline constexpr size_t kHidReportStreamOffset = 1;  // the stream bytes follow the length byte
inline constexpr size_t kHidReportPayloadMax = kHidReportBytes - kHidReportStreamOffset;  // 63

// ceil(stream_bytes / 63): how many reports carry that many stream bytes; 0 for none.
constexpr size_t hid_report_count(size_t stream_bytes) {
  return (stream_bytes + kHidReportPayloadMax - 1) / kHidReportPayloadMax;
}

// Completes a report whose `stream_bytes` (at most 63) are already at report + kHidReportStreamOffset:
// the length byte in front, zeros after. `report` holds kHidReportBytes.
void finish_hid_report(uint8_t* report, size_t stream_bytes);

// Fills one report (kHidReportBytes) with the first up to 63 of `length` stream bytes; returns how
// many it took.
size_t encode_hid_report(const uint8_t* stream, size_t length, uint8_t* report);

enum class HidReportStatus : uint8_t {
  payload,     // 1..63 stream bytes
  empty,       // length byte 0: nothing to add
  bad_length,  // length byte > 63
  truncated,   // fewer bytes arrived than the length byte claims (or none at all)
};

struct HidReportView {
  HidReportStatus status;
  const uint8_t* payload;  // inside the report; `length` bytes, non-empty only for payload
  size_t length;
};

// Reads one report as received (without a report-ID byte); `received` may be below 64.
HidReportView decode_hid_report(const uint8_t* report, size_t received);

}  // namespace radbake::protocol
