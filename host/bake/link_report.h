// report.json's "link": what one solve cost on the wire, as the difference of the link's counters
// before and after it (a kept target's link counts every bake it served).
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "target/target_link.h"

namespace radbake::bake {

// What the solve's traffic would take on a board's USB link (README "The wire protocol"): the
// bytes both ways at the link's best rate, plus one USB frame interval a round trip for bulk and
// two for HID (an interrupt OUT report in one frame, its answer at the earliest in the next),
// which a stop-and-wait link pays per request.
struct LinkProjection {
  double usb_bulk_seconds = 0;  // at 1.2 MB/s, full-speed bulk's practical best
  double hid_seconds = 0;       // at 64 KB/s, one 64-byte report each way a 1 ms frame
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LinkProjection, usb_bulk_seconds, hid_seconds)
inline constexpr double kUsbBulkBytesPerSecond = 1.2e6, kHidBytesPerSecond = 64e3;
inline constexpr double kUsbFrameSeconds = 1e-3;
LinkProjection project_link(std::uint64_t bytes, std::uint64_t round_trips);

struct LinkReport {
  std::uint64_t bytes_sent = 0;
  std::map<std::string, std::uint64_t> bytes_sent_by_request;  // request name → bytes, those that sent any
  std::uint64_t bytes_received = 0;
  std::uint64_t frames_sent = 0, frames_received = 0;
  std::uint64_t retransmits = 0, timeouts = 0;
  std::uint64_t window = 1;          // streaming COLUMN requests in flight at most, as negotiated (protocol/messages.h)
  std::uint64_t most_in_flight = 0;  // the most that were, since the link's handshake
  std::uint64_t requests = 0;        // round trips when nothing is lost (fewer with a window)
  double seconds = 0;                // measured: wall time in the requests, the target's work included
  LinkProjection projected;          // the same bytes and requests over a board's USB
};
// Its fields are report.json's keys: one list for writing and reading back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LinkReport, bytes_sent, bytes_sent_by_request, bytes_received, frames_sent, frames_received,
                                   retransmits, timeouts, window, most_in_flight, requests, seconds, projected)

LinkReport link_report(const LinkStats& before, const LinkStats& after);

}  // namespace radbake::bake
