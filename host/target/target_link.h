// The host's end of the protocol: one request at a time, each answered by the target (the answer
// is the acknowledgement), retransmitted on a timeout, a refusal or a damaged answer, with a
// bounded number of attempts. The wait before a resend follows the measured round trip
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

  const LinkStats& stats() const { return stats_; }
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
  void shrink();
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
