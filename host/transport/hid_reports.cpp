#include "transport/hid_reports.h"

namespace radbake {

using protocol::HidReportStatus;

std::vector<HidReport> split_into_reports(std::span<const std::uint8_t> stream) {
  std::vector<HidReport> reports(protocol::hid_report_count(stream.size()));
  std::size_t at = 0;
  for (HidReport& report : reports) at += protocol::encode_hid_report(stream.data() + at, stream.size() - at, report.data());
  return reports;
}

void append_report(JoinedStream& joined, std::span<const std::uint8_t> report) {
  const protocol::HidReportView view = protocol::decode_hid_report(report.data(), report.size());
  switch (view.status) {
    case HidReportStatus::payload: joined.bytes.insert(joined.bytes.end(), view.payload, view.payload + view.length); break;
    case HidReportStatus::empty: ++joined.empty_reports; break;
    case HidReportStatus::bad_length:
    case HidReportStatus::truncated: ++joined.malformed_reports; break;
  }
}

JoinedStream join_reports(std::span<const HidReport> reports) {
  JoinedStream joined;
  for (const HidReport& report : reports) append_report(joined, report);
  return joined;
}

}  // namespace radbake
