#include "target/column_window.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace radbake {
namespace {

using protocol::MessageType;
using protocol::TargetState;
// Refusals of our frames in a row before the payload budget goes down (as request()'s).
constexpr int kDamagedBeforeShrink = 3;

bool asking(const protocol::StatusReply& s) { return s.state == TargetState::need_column || s.state == TargetState::solving; }

}  // namespace

protocol::StatusReply status_of(const Answer& a, std::uint16_t n) {
  protocol::StatusReply s{};
  if (a.type != MessageType::status_reply || !protocol::decode(a.payload.data(), a.payload.size(), &s))
    throw LinkError(std::string("expected STATUS_REPLY, got ") + protocol::message_type_name(a.type));
  if (asking(s) && (s.shooter >= n || (s.following != protocol::kNoPatch && s.following >= n)))
    throw LinkError("STATUS_REPLY names shooter " + std::to_string(s.shooter) + ", following " + std::to_string(s.following) +
                    ", in a scene of " + std::to_string(n) + " patches");
  return s;
}

ColumnWindow::ColumnWindow(TargetLink& link, std::uint16_t patch_count, BuildRun build)
    : link_(link), n_(patch_count), build_(std::move(build)) {}

// Where the target's count of each column will be once the runs in flight arrive, in the order
// they were sent, none lost: the next run starts there.
std::optional<ColumnWindow::Run> ColumnWindow::next_run(const protocol::StatusReply& status) const {
  const auto held = [&](std::uint16_t column, std::uint16_t received) {
    for (const InFlight& f : flight_)
      if (f.column == column && f.offset <= received) received = std::max<std::uint16_t>(received, f.offset + f.count);
    return received;
  };
  if (!asking(status)) return std::nullopt;
  const std::uint16_t shooter = held(status.shooter, status.shooter_received);
  if (shooter < n_) return Run{status.shooter, shooter, false};
  if (status.following == protocol::kNoPatch) return std::nullopt;
  const std::uint16_t following = held(status.following, status.following_received);
  if (following < n_) return Run{status.following, following, true};
  return std::nullopt;
}

void ColumnWindow::send_run(const Run& run) {
  std::uint16_t count = 0;
  const std::vector<std::uint8_t> payload = build_(run.column, run.offset, &count);
  const TargetLink::Posted posted = link_.post(MessageType::column, payload);
  flight_.push_back(
      {posted.sequence, run.column, run.offset, count, payload.size(), posted.wire_bytes, std::chrono::steady_clock::now()});
  if (run.ahead) ++runs_sent_ahead_;
  Sent* sent = std::find_if(std::begin(sent_), std::end(sent_), [&](const Sent& s) { return s.column == run.column; });
  if (sent == std::end(sent_)) {  // a column newly asked for: it replaces the one longest unused
    sent_[1] = sent_[0];
    sent = &sent_[0];
    *sent = Sent{run.column, 0};
  }
  if (run.offset < sent->to) ++link_.counters().retransmits;
  sent->to = std::max<std::uint16_t>(sent->to, run.offset + count);
}

void ColumnWindow::poll() {
  const TargetLink::Posted posted = link_.post(MessageType::status, {});
  flight_.push_back({posted.sequence, protocol::kNoPatch, 0, 0, 0, posted.wire_bytes, std::chrono::steady_clock::now()});
}

protocol::StatusReply ColumnWindow::drive(protocol::StatusReply status,
                                          const std::function<void(const protocol::StatusReply&)>& progress) {
  LinkStats& stats = link_.counters();
  const auto started = std::chrono::steady_clock::now();
  const std::uint64_t frames_before = stats.frames_sent;
  struct Timed {  // counted on every way out, as request()'s
    LinkStats& stats;
    std::chrono::steady_clock::time_point started;
    std::uint64_t frames_before;
    ~Timed() {
      stats.requests += stats.frames_sent - frames_before;
      stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }
  } timed{stats, started, frames_before};

  const LinkOptions& options = link_.options();
  int timeouts = 0, silent = 0, damaged_in_row = 0, refused = 0, damaged = 0;
  // Each turn sends, or waits for something that comes back, or times out; the counts bound it:
  // silence ends after `attempts` timeouts in a row, damage after `damaged_sends` window-fulls.
  while (asking(status)) {
    while (flight_.size() < link_.window()) {
      const std::optional<Run> run = next_run(status);
      if (!run) {
        if (flight_.empty()) poll();  // nothing to send: ask how the target's shots go
        break;
      }
      send_run(*run);
    }
    stats.most_in_flight = std::max<std::uint64_t>(stats.most_in_flight, flight_.size());
    if (refused + damaged >= options.damaged_sends * link_.window()) {
      bool at_least = false;
      const double rate = link_.damage_rate(&at_least);
      throw LinkError(link_.transport().describe() + ": no good answer to COLUMN in " + std::to_string(refused + damaged) +
                      " answers in a row, " + std::to_string(refused) + " refused by the target, " + std::to_string(damaged) +
                      " arrived damaged; the link corrupts " + (at_least ? "at least " : "about ") +
                      std::to_string(std::lround(rate * 1e4)) +
                      " in 10^4 bytes: check the cable, its length and the link's speed");
    }
    const auto deadline = flight_.front().sent_at + link_.timer().wait(timeouts);
    TargetLink::Arrival a = link_.collect(deadline);
    switch (a.kind) {
      case TargetLink::Arrival::frame: {
        const auto it = std::find_if(flight_.begin(), flight_.end(), [&](const InFlight& f) { return f.sequence == a.sequence; });
        if (it == flight_.end()) {
          ++stats.stale_answers;  // a duplicate, or the answer to a frame given up on at a timeout
          break;
        }
        const InFlight answered = *it;
        // The target acts in arrival order: what was sent before it has been acted on or was lost.
        flight_.erase(flight_.begin(), it + 1);
        link_.timer().sample(std::chrono::duration_cast<RetransmitTimer::Duration>(std::chrono::steady_clock::now() -
                                                                                   answered.sent_at));  // sent once: clean
        link_.observe_frame(answered.wire_bytes, false);
        if (damaged_in_row == 0 && timeouts == 0 && link_.budget().at_budget(answered.payload_bytes)) link_.budget().clean();
        const MessageType type = answered.column == protocol::kNoPatch ? MessageType::status : MessageType::column;
        if (a.answer.type == MessageType::error) link_.throw_refusal(type, a.answer);
        status = status_of(a.answer, n_);
        timeouts = silent = damaged_in_row = refused = damaged = 0;
        if (progress) progress(status);
        break;
      }
      case TargetLink::Arrival::refused: {
        // Our frame arrived damaged and was not acted on: if the refusal names it, send again
        // from it now, rather than when the answers after it show the gap.
        const auto it = std::find_if(flight_.begin(), flight_.end(), [&](const InFlight& f) { return f.sequence == a.sequence; });
        if (it != flight_.end()) {
          link_.observe_frame(it->wire_bytes, true);
          flight_.erase(it);
        }
        ++refused;
        silent = 0;
        if (++damaged_in_row >= kDamagedBeforeShrink) {
          damaged_in_row = 0;
          link_.shrink();  // the runs sent from now on are built at the smaller budget
        }
        break;
      }
      case TargetLink::Arrival::damaged:
        ++damaged;  // an answer lost: the next one acknowledges as much
        silent = 0;
        break;
      case TargetLink::Arrival::timed_out:
        ++timeouts;
        silent = a.heard ? 0 : silent + 1;
        if (silent >= options.attempts)
          throw LinkError(link_.transport().describe() + " did not answer COLUMN or STATUS after " + std::to_string(silent) +
                          " timeouts in a row, with " + std::to_string(flight_.size()) +
                          " requests in flight: is the target running and on this link?");
        // Lost, or their answers were: either way the next answer says what the target holds.
        flight_.clear();
        break;
    }
  }
  return status;
}

}  // namespace radbake
