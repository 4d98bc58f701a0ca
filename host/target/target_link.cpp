#include "target/target_link.h"

#include <string>

namespace radbake {
namespace {

using protocol::message_type_name;
using protocol::MessageType;
constexpr std::size_t kLargestAnswer = 0xFFFF;  // any payload a target may send

}  // namespace

TargetLink::TargetLink(Transport& transport, LinkOptions options)
    : transport_(transport),
      options_(options),
      receive_buffer_(protocol::frame_wire_bytes(kLargestAnswer)),
      decoder_(receive_buffer_.data(), receive_buffer_.size()) {}

const protocol::HelloReply& TargetLink::handshake() {
  std::vector<std::uint8_t> payload(2);
  protocol::encode_hello(protocol::kProtocolVersion, payload.data(), payload.size());
  Answer answer;
  try {
    answer = request(MessageType::hello, payload);
  } catch (const TargetError& e) {
    if (e.reply().code == protocol::ErrorCode::bad_version)
      throw LinkError(transport_.describe() + " speaks protocol version " + std::to_string(e.reply().value) +
                      ", this host speaks " + std::to_string(protocol::kProtocolVersion) +
                      ": flash firmware built from this release, or use the radbake that matches it");
    throw;
  }
  protocol::HelloReply hello{};
  if (answer.type != MessageType::hello_reply || !protocol::decode(answer.payload.data(), answer.payload.size(), &hello))
    throw LinkError(transport_.describe() + " answered HELLO with a malformed " + message_type_name(answer.type));
  if (hello.protocol_version != protocol::kProtocolVersion)
    throw LinkError(std::string("target '") + hello.target_name + "' speaks protocol version " +
                    std::to_string(hello.protocol_version) + ", this host speaks " + std::to_string(protocol::kProtocolVersion) +
                    ": update the firmware or the host tool");
  // The name goes to terminals and into JSON reports (which refuse invalid UTF-8 when written: a
  // bake's report would fail at its end), so only printable ASCII is kept of what a board says.
  for (char& c : hello.target_name)
    if (c != '\0' && (c < 0x20 || c > 0x7E)) c = '?';
  hello_ = hello;
  session_ = hello.session;
  return hello_;
}

Answer TargetLink::request(MessageType type, const std::vector<std::uint8_t>& payload) {
  const std::uint16_t sequence = ++sequence_;
  const protocol::FrameHeader header{static_cast<std::uint8_t>(type), 0, sequence, session_,
                                     static_cast<std::uint16_t>(payload.size())};
  std::vector<std::uint8_t> scratch(payload.size() + protocol::kFrameOverhead);
  std::vector<std::uint8_t> wire(protocol::frame_wire_bytes(payload.size()));
  const std::size_t n = protocol::encode_frame(header, payload.data(), scratch.data(), scratch.size(), wire.data(), wire.size());
  wire.resize(n);

  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    if (attempt > 0) ++stats_.retransmits;
    try {
      transport_.write(wire);
    } catch (const TransportError& e) {
      throw LinkError(failure(e) + " (sending " + message_type_name(type) + ")");
    }
    stats_.bytes_sent += wire.size();
    stats_.bytes_by_request[type] += wire.size();
    ++stats_.frames_sent;
    Answer answer;
    try {
      if (!await(sequence, answer, std::chrono::steady_clock::now() + options_.timeout)) continue;
    } catch (const TransportError& e) {
      throw LinkError(failure(e) + " (awaiting the answer to " + message_type_name(type) + ")");
    }
    if (answer.type != MessageType::error) return answer;
    protocol::ErrorReply e{};
    if (!protocol::decode(answer.payload.data(), answer.payload.size(), &e))
      throw LinkError(transport_.describe() + " answered " + message_type_name(type) + " with a malformed ERROR");
    if (e.code == protocol::ErrorCode::wrong_session && type != MessageType::hello)
      throw TargetResetError(transport_.describe() + " has restarted since the handshake (its session is now " +
                             std::to_string(e.value) + ", was " + std::to_string(session_) + ")");
    throw TargetError(type, e,
                      transport_.describe() + " refused " + message_type_name(type) + ": " + protocol::error_code_name(e.code) +
                          " (detail " + std::to_string(e.detail) + ", value " + std::to_string(e.value) + ")");
  }
  throw LinkError(transport_.describe() + " did not answer " + message_type_name(type) + " after " +
                  std::to_string(options_.attempts) + " attempts, " + std::to_string(options_.timeout.count()) +
                  " ms each: is the target running and on this link?");
}

// A transport's error as the link reports it: named by the transport once (most transports'
// messages already begin with their name).
std::string TargetLink::failure(const TransportError& e) const {
  const std::string name = transport_.describe();
  const std::string what = e.what();
  return what.starts_with(name) ? what : name + ": " + what;
}

// Waits for the answer to `sequence`. False on a timeout or a refusal (the caller resends).
// Bytes after the answer stay in pending_ for the next request: nothing read is dropped.
bool TargetLink::await(std::uint16_t sequence, Answer& answer, std::chrono::steady_clock::time_point deadline) {
  bool refused = false;
  for (;;) {
    while (pending_at_ < pending_.size()) {
      const protocol::DecodeStatus status = decoder_.feed(pending_[pending_at_++]);
      if (status == protocol::DecodeStatus::none) continue;
      if (status != protocol::DecodeStatus::frame) {
        ++stats_.corrupt_received;  // a damaged answer: a retransmission will bring it again
        continue;
      }
      const protocol::Frame& f = decoder_.frame();
      ++stats_.frames_received;
      if (f.header.flags & protocol::kFlagUnsequenced) {
        ++stats_.refusals;  // the target could not read something we sent
        refused = true;
        continue;
      }
      if (f.header.sequence != sequence) {
        ++stats_.stale_answers;  // an answer to an earlier attempt, or a duplicate
        continue;
      }
      answer.type = static_cast<protocol::MessageType>(f.header.type);
      answer.payload.assign(f.payload, f.payload + f.header.length);
      return true;
    }
    if (refused) return false;  // resend now rather than wait out the timeout
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      ++stats_.timeouts;
      return false;
    }
    pending_.resize(4096);
    pending_at_ = 0;
    std::size_t n = 0;
    try {
      n = transport_.read(pending_,
                          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now) + std::chrono::milliseconds(1));
    } catch (const TransportError&) {
      pending_.clear();
      throw;
    }
    pending_.resize(n);
    stats_.bytes_received += n;
  }
}

}  // namespace radbake
