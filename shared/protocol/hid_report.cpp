#include "radbake/protocol/hid_report.h"

namespace radbake::protocol {

void finish_hid_report(uint8_t* report, size_t stream_bytes) {
  report[0] = static_cast<uint8_t>(stream_bytes);
  for (size_t k = kHidReportStreamOffset + stream_bytes; k < kHidReportBytes; ++k) report[k] = 0;
}

size_t encode_hid_report(const uint8_t* stream, size_t length, uint8_t* report) {
  const size_t n = length < kHidReportPayloadMax ? length : kHidReportPayloadMax;
  for (size_t k = 0; k < n; ++k) report[kHidReportStreamOffset + k] = stream[k];
  finish_hid_report(report, n);
  return n;
}

HidReportView decode_hid_report(const uint8_t* report, size_t received) {
  if (received == 0) return {HidReportStatus::truncated, nullptr, 0};
  const size_t length = report[0];
  if (length == 0) return {HidReportStatus::empty, nullptr, 0};
  if (length > kHidReportPayloadMax) return {HidReportStatus::bad_length, nullptr, 0};
  if (kHidReportStreamOffset + length > received) return {HidReportStatus::truncated, nullptr, 0};
  return {HidReportStatus::payload, report + kHidReportStreamOffset, length};
}

}  // namespace radbake::protocol
