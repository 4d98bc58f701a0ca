// A streaming solve's columns with several COLUMN runs in flight (the window, protocol/messages.h):
// go-back-N with the target's STATUS counts as the cumulative acknowledgement. The host sends the
// shooter's column, then the following one's, without waiting for each answer, up to the link's
// window; every answer says what the target holds, and what was sent after it and is still in
// flight is assumed to arrive in order, so the next run starts past it. A run that was lost shows
// as a count that stops short (the runs after it are answered and not stored), and the host sends
// again from there; a refusal of our frame takes it out of flight at once; a timeout takes out
// all. Every run is built anew at the link's payload budget (link_damage.h), and every send is
// once under its sequence number, so each answer gives the retransmit timer a clean round trip.
// The solve does not depend on the window: the target shoots the same columns in the same order.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "target/target_link.h"

namespace radbake {

// A STATUS_REPLY for a scene of n patches, checked: the columns it asks for are the scene's.
protocol::StatusReply status_of(const Answer& a, std::uint16_t n);

class ColumnWindow {
 public:
  // The COLUMN payload of the run of `column` from `offset`; *count: the entries it holds.
  using BuildRun = std::function<std::vector<std::uint8_t>(std::uint16_t column, std::uint16_t offset, std::uint16_t* count)>;
  ColumnWindow(TargetLink& link, std::uint16_t patch_count, BuildRun build);

  // From SOLVE's STATUS until the target stops asking for columns (done, or failed): the last
  // STATUS. Throws what TargetLink::request would: TargetError, TargetResetError, LinkError.
  protocol::StatusReply drive(protocol::StatusReply status, const std::function<void(const protocol::StatusReply&)>& progress);

  std::uint64_t runs_sent_ahead() const { return runs_sent_ahead_; }

 private:
  struct InFlight {
    std::uint16_t sequence;
    std::uint16_t column;  // kNoPatch: a STATUS poll
    std::uint16_t offset, count;
    std::size_t payload_bytes, wire_bytes;
    std::chrono::steady_clock::time_point sent_at;
  };
  struct Run {
    std::uint16_t column, offset;
    bool ahead;  // the following shooter's
  };
  std::optional<Run> next_run(const protocol::StatusReply& status) const;
  void send_run(const Run& run);
  void poll();
  TargetLink& link_;
  std::uint16_t n_;
  BuildRun build_;
  std::deque<InFlight> flight_;
  // The furthest entry sent of the (at most two) columns the target asked for last: a run below
  // it is a retransmission.
  struct Sent {
    std::uint16_t column = protocol::kNoPatch;
    std::uint16_t to = 0;
  } sent_[2];
  std::uint64_t runs_sent_ahead_ = 0;
};

}  // namespace radbake
