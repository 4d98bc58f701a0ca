// The host's end of the protocol: one request at a time, each answered by the target (the answer
// is the acknowledgement), retransmitted on a timeout or a refusal, with a bounded number of
// attempts. Counts everything it does, for reports and for the tests that prove what was sent.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/messages.h"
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

// The target stopped answering (every attempt timed out) or the link failed.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkOptions {
  std::chrono::milliseconds timeout{500};  // for one answer
  int attempts = 8;                        // sends of one request before giving up
};

struct LinkStats {
  std::uint64_t bytes_sent = 0, bytes_received = 0;
  std::uint64_t frames_sent = 0, frames_received = 0;
  std::uint64_t retransmits = 0, timeouts = 0, refusals = 0, stale_answers = 0, corrupt_received = 0;
  std::map<protocol::MessageType, std::uint64_t> bytes_by_request;  // wire bytes sent, per request type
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
  // TargetResetError when the target reports another session, LinkError when it does not answer.
  Answer request(protocol::MessageType type, const std::vector<std::uint8_t>& payload);

  const LinkStats& stats() const { return stats_; }
  Transport& transport() { return transport_; }

 private:
  // Throws TransportError from the transport, unwrapped: request() says which request it was.
  bool await(std::uint16_t sequence, Answer& answer, std::chrono::steady_clock::time_point deadline);
  std::string failure(const TransportError& e) const;
  Transport& transport_;
  LinkOptions options_;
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
