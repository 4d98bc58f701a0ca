// The host's end of the protocol: one request at a time, each answered by the target (the answer
// is the acknowledgement), retransmitted on a timeout, a refusal or a damaged answer, with a
// bounded number of attempts; or, for a streaming solve's columns, several in flight (the window:
// column_window.h drives it through post() and collect()). The wait before a resend follows the measured round trip
// (retransmit_timer.h); the payload size for runs follows the damage seen (link_damage.h). When it
// gives up it says which it met: silence, or answers that were all refused or damaged, with the
// corruption rate they imply. Counts everything it does, for reports and for the tests.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/messages.h"
#include "target/link_damage.h"
#include "target/retransmit_timer.h"
#include "transport/transport.h"

namespace radbake {

// The target answered with ERROR: what it refused and why.
class TargetError : public std::runtime_error {
 public:
  TargetError(protocol::MessageType request, const protocol::ErrorReply& reply, const std::string& what)
      : std::runtime_error(what), request_(request), reply_(reply) {}
  protocol::MessageType request() const { return request_; }
  const protocol::ErrorReply& reply() const { return reply_; }

 private:
  protocol::MessageType request_;
  protocol::ErrorReply reply_;
};

// The target no longer knows our session: it has reset since the handshake.
class TargetResetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The target stopped answering (every attempt timed out), its answers kept arriving refused or
// damaged, or the link failed.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by request() for a request built at the payload budget (its `built_for`) whose frames
// kept meeting damage, once the budget has shrunk below that size: the caller builds it again,
// smaller. The target may or may not have acted on it (its answer may be what was lost).
class PayloadShrunk : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkOptions {
  std::chrono::milliseconds timeout{500};  // the longest wait for one answer; also the first, before a round trip is measured
  int attempts = 8;                        // sends in a row that draw nothing back: then the target is silent
  int damaged_sends = 64;                  // sends of one request in all, when what comes back is refused or damaged
  // The floor under the measured round trip's timeout: above a busy machine's scheduling stalls
  // (two cores, a dozen runnable processes: tens of ms), which would otherwise resend for nothing.
  std::chrono::milliseconds shortest_timeout{50};
  // The most streaming COLUMN requests this host keeps in flight; the link uses the smaller of
  // this and the board's window (HELLO_REPLY). 1: stop-and-wait.
  std::uint8_t window = protocol::kMaxWindow;
};

struct LinkStats {
  std::uint64_t bytes_sent = 0, bytes_received = 0;
  std::uint64_t frames_sent = 0, frames_received = 0;
  std::uint64_t retransmits = 0, timeouts = 0, refusals = 0, stale_answers = 0, corrupt_received = 0;
  std::uint64_t payload_shrinks = 0;                                // times the payload budget went down
  std::uint16_t smallest_payload = 0;                               // the smallest budget used since the handshake
  std::map<protocol::MessageType, std::uint64_t> bytes_by_request;  // wire bytes sent, per request type
  // Requests made (each one round trip when nothing is lost: the link is stop-and-wait) and the
  // wall time spent in them, from the first send to the answer or the failure.
  std::uint64_t requests = 0;
  double seconds = 0;
  // The window: as negotiated at the last handshake, and the most requests that were in flight at once.
  std::uint8_t window = 1;
  std::uint64_t most_in_flight = 0;
};

struct Answer {
  protocol::MessageType type;
  std::vector<std::uint8_t> payload;
};

class TargetLink {
 public:
  explicit TargetLink(Transport& transport, LinkOptions options = {});

  // HELLO: checks the protocol version and remembers the target's session. Throws LinkError
  // naming the target and versions when they are incompatible.
  const protocol::HelloReply& handshake();
  const protocol::HelloReply& target() const { return hello_; }

  // Sends one request and returns the answer. Throws TargetError for an ERROR answer,
  // TargetResetError when the target reports another session, LinkError when it does not answer
  // or no answer gets through, PayloadShrunk as that class says. `built_for`: the payload size
  // (its own or its answer's) the request was built at from payload_budget(); 0, the default,
  // for a request that cannot be built smaller, which PayloadShrunk never ends.
  Answer request(protocol::MessageType type, const std::vector<std::uint8_t>& payload, std::size_t built_for = 0);

  // The payload size to build runs at now: at most the target's max_payload (after the handshake).
  std::uint16_t payload_budget() const { return budget_.payload(); }
  // The corruption rate per byte the recent frames imply (link_damage.h).
  double damage_rate(bool* at_least = nullptr) const { return damage_.rate(at_least); }
  // COLUMN requests in flight at most: the smaller of the options' and the board's window.
  std::uint8_t window() const { return stats_.window; }

  // The window's primitives (column_window.h). post() sends a request without waiting and returns
  // its sequence number and wire bytes; collect() returns the next thing that comes back.
  struct Posted {
    std::uint16_t sequence;
    std::size_t wire_bytes;
  };
  Posted post(protocol::MessageType type, const std::vector<std::uint8_t>& payload);
  struct Arrival {
    enum Kind { frame, refused, damaged, timed_out } kind = timed_out;
    std::uint16_t sequence = 0;     // frame, refused (as far as the refused header was read)
    Answer answer;                  // frame
    protocol::ErrorCode refusal{};  // refused
    std::size_t wire_bytes = 0;     // frame, damaged: the bytes it took
    bool heard = false;             // timed_out: some bytes came, none of them a frame
  };
  // Waits until the deadline for one; `wait` false: only from the bytes already read (timed_out
  // when they hold none, without counting a timeout).
  Arrival collect(std::chrono::steady_clock::time_point deadline, bool wait = true);
  // What an answer of ERROR to `type` means, thrown: TargetResetError or TargetError.
  [[noreturn]] void throw_refusal(protocol::MessageType type, const Answer& answer) const;
  // The round trip and damage bookkeeping request() does, for requests in a window.
  RetransmitTimer& timer() { return timer_; }
  void observe_frame(std::size_t wire_bytes, bool damaged) { damage_.observe(wire_bytes, damaged); }
  FrameBudget& budget() { return budget_; }
  void shrink();
  LinkStats& counters() { return stats_; }

  const LinkStats& stats() const { return stats_; }
  const LinkOptions& options() const { return options_; }
  Transport& transport() { return transport_; }

 private:
  // How one wait for an answer ended.
  struct Outcome {
    enum Kind { answered, refused, damaged, timed_out } kind = timed_out;
    protocol::ErrorCode refusal{};  // refused: what the target said of our frame
    bool heard = false;             // timed_out: some bytes came, none of them the answer
  };
  struct Tally;  // one request's attempts, for its diagnosis
  // Throws TransportError from the transport, unwrapped: request() says which request it was.
  Outcome await(std::uint16_t sequence, Answer& answer, std::chrono::steady_clock::time_point deadline);
  Answer exchange(protocol::MessageType type, const std::vector<std::uint8_t>& payload, std::size_t built_for);
  std::string failure(const TransportError& e) const;
  std::string silence(protocol::MessageType type, const Tally& tally) const;
  std::string damage(protocol::MessageType type, const Tally& tally, std::size_t wire_bytes) const;
  std::vector<std::uint8_t> framed(protocol::MessageType type, const std::vector<std::uint8_t>& payload,
                                   std::uint16_t sequence) const;
  Transport& transport_;
  LinkOptions options_;
  RetransmitTimer timer_;
  DamageEstimate damage_;
  FrameBudget budget_;
  std::size_t frame_bytes_ = 0;  // bytes fed to the decoder since the last delimiter
  protocol::HelloReply hello_{};
  std::uint32_t session_ = 0;
  std::uint16_t sequence_ = 0;
  std::vector<std::uint8_t> receive_buffer_;
  std::vector<std::uint8_t> pending_;  // bytes read but not yet fed to the decoder
  std::size_t pending_at_ = 0;
  protocol::FrameDecoder decoder_;
  LinkStats stats_;
};

}  // namespace radbake
