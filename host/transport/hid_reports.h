// The host's side of the HID report framing (radbake/protocol/hid_report.h, which the firmware
// uses too): a whole stream split into reports, and reports joined back into the stream, counting
// the reports that carried nothing and the malformed ones whose bytes were dropped.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "radbake/protocol/hid_report.h"

namespace radbake {

using HidReport = std::array<std::uint8_t, protocol::kHidReportBytes>;

// protocol::hid_report_count(stream.size()) reports: full ones of 63 bytes, the last one holding
// the remainder (zero-padded).
std::vector<HidReport> split_into_reports(std::span<const std::uint8_t> stream);

struct JoinedStream {
  std::vector<std::uint8_t> bytes;
  std::size_t empty_reports = 0;
  std::size_t malformed_reports = 0;  // bad_length or truncated, whose bytes were dropped
};

// Adds one report's stream bytes to `joined`, or counts it as empty or malformed; `report` may be
// shorter than 64 (as received).
void append_report(JoinedStream& joined, std::span<const std::uint8_t> report);

// The stream carried by a sequence of reports.
JoinedStream join_reports(std::span<const HidReport> reports);

}  // namespace radbake
