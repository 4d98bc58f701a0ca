#include "target/target_link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/interruption.h"

namespace radbake {
namespace {

using protocol::message_type_name;
using protocol::MessageType;
constexpr std::size_t kLargestAnswer = 0xFFFF;  // any payload a target may send
// Sends in a row met by damage before a request that may be built smaller is (link_damage.h).
constexpr int kDamagedBeforeShrink = 3;

}  // namespace

TargetLink::TargetLink(Transport& transport, LinkOptions options)
    : transport_(transport),
      options_(options),
      timer_(options.timeout, options.shortest_timeout, options.timeout),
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
  stats_.window = std::max<std::uint8_t>(1, std::min(options_.window, hello.window));
  if (budget_.payload() > hello.max_payload || stats_.smallest_payload == 0) {
    budget_.reset(hello.max_payload);  // the target's largest, until damage says otherwise
    stats_.smallest_payload = hello.max_payload;
  }
  return hello_;
}

// One request's attempts, for its diagnosis.
struct TargetLink::Tally {
  int sends = 0, timeouts = 0, silent_in_row = 0, damaged_answers = 0, refused = 0;
  int heard = 0;                                // timeouts after bytes that made no whole frame
  std::map<protocol::ErrorCode, int> refusals;  // by what the target said of our frame
  RetransmitTimer::Duration shortest_wait = RetransmitTimer::Duration::max(), longest_wait{0};
  bool met_damage() const { return refused + damaged_answers > 0; }
};

Answer TargetLink::request(MessageType type, const std::vector<std::uint8_t>& payload, std::size_t built_for) {
  // Counted on every way out, a failure's too: the time a bake spent on the link is all of it.
  struct Timed {
    LinkStats& stats;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~Timed() {
      ++stats.requests;
      stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } timed{stats_};
  return exchange(type, payload, built_for);
}

std::vector<std::uint8_t> TargetLink::framed(MessageType type, const std::vector<std::uint8_t>& payload,
                                             std::uint16_t sequence) const {
  const protocol::FrameHeader header{static_cast<std::uint8_t>(type), 0, sequence, session_,
                                     static_cast<std::uint16_t>(payload.size())};
  std::vector<std::uint8_t> scratch(payload.size() + protocol::kFrameOverhead);
  std::vector<std::uint8_t> wire(protocol::frame_wire_bytes(payload.size()) + 1);
  const std::size_t n = protocol::encode_frame(header, payload.data(), scratch.data(), scratch.size(), wire.data(), wire.size());
  // A second delimiter, which the target's decoder takes for an empty frame and ignores: if the
  // link loses the frame's own, this one still ends it, rather than the next send.
  wire[n] = 0;
  wire.resize(n + 1);
  return wire;
}

TargetLink::Posted TargetLink::post(MessageType type, const std::vector<std::uint8_t>& payload) {
  const std::uint16_t sequence = ++sequence_;
  const std::vector<std::uint8_t> wire = framed(type, payload, sequence);
  try {
    transport_.write(wire);
  } catch (const TransportError& e) {
    throw LinkError(failure(e) + " (sending " + message_type_name(type) + ")");
  }
  stats_.bytes_sent += wire.size();
  stats_.bytes_by_request[type] += wire.size();
  ++stats_.frames_sent;
  return {sequence, wire.size()};
}

void TargetLink::throw_refusal(MessageType type, const Answer& answer) const {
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

Answer TargetLink::exchange(MessageType type, const std::vector<std::uint8_t>& payload, std::size_t built_for) {
  const std::uint16_t sequence = ++sequence_;
  const std::vector<std::uint8_t> wire = framed(type, payload, sequence);

  Tally tally;
  int damaged_in_row = 0;  // sends in a row whose answer was a refusal or damaged
  for (;;) {
    if (tally.sends >= std::max(options_.attempts, options_.damaged_sends))
      throw LinkError(tally.met_damage() ? damage(type, tally, wire.size()) : silence(type, tally));
    if (tally.sends > 0) ++stats_.retransmits;
    try {
      transport_.write(wire);
    } catch (const TransportError& e) {
      throw LinkError(failure(e) + " (sending " + message_type_name(type) + ")");
    }
    stats_.bytes_sent += wire.size();
    stats_.bytes_by_request[type] += wire.size();
    ++stats_.frames_sent;
    ++tally.sends;
    const auto sent_at = std::chrono::steady_clock::now();
    const RetransmitTimer::Duration wait = timer_.wait(tally.timeouts);
    tally.shortest_wait = std::min(tally.shortest_wait, wait);
    tally.longest_wait = std::max(tally.longest_wait, wait);
    Answer answer;
    Outcome outcome;
    try {
      outcome = await(sequence, answer, sent_at + wait);
    } catch (const TransportError& e) {
      throw LinkError(failure(e) + " (awaiting the answer to " + message_type_name(type) + ")");
    }
    // Karn: after a timeout, what comes back may be late news of an earlier send; before one,
    // every earlier send was answered (refused or damaged), so this one's round trip is measured.
    if (outcome.kind != Outcome::timed_out && tally.timeouts == 0)
      timer_.sample(std::chrono::duration_cast<RetransmitTimer::Duration>(std::chrono::steady_clock::now() - sent_at));
    if (outcome.kind == Outcome::answered) {
      damage_.observe(wire.size(), false);
      if (budget_.at_budget(std::max(payload.size(), answer.payload.size()))) {
        if (tally.met_damage()) shrink();
        else if (tally.timeouts == 0) budget_.clean();
      }
      if (answer.type != MessageType::error) return answer;
      throw_refusal(type, answer);
    }
    if (outcome.kind == Outcome::timed_out) {
      ++tally.timeouts;
      if (outcome.heard) ++tally.heard;
      tally.silent_in_row = outcome.heard ? 0 : tally.silent_in_row + 1;
      if (tally.silent_in_row >= options_.attempts) throw LinkError(silence(type, tally));
      continue;
    }
    // Refused or damaged: the target is there; resend now rather than wait out a timeout.
    tally.silent_in_row = 0;
    if (outcome.kind == Outcome::refused) {
      damage_.observe(wire.size(), true);
      ++tally.refused;
      ++tally.refusals[outcome.refusal];
    } else {
      ++tally.damaged_answers;
    }
    // A frame that keeps meeting damage may pass smaller: let the caller build it again.
    if (++damaged_in_row >= kDamagedBeforeShrink && built_for > budget_.smallest()) {
      damaged_in_row = 0;
      shrink();
      if (budget_.payload() < built_for)
        throw PayloadShrunk(message_type_name(type) + std::string(" built for ") + std::to_string(built_for) +
                            " bytes kept arriving damaged: the payload budget is now " + std::to_string(budget_.payload()));
    }
  }
}

void TargetLink::shrink() {
  if (!budget_.shrink(damage_.rate())) return;
  ++stats_.payload_shrinks;
  stats_.smallest_payload = std::min(stats_.smallest_payload, budget_.payload());
}

namespace {

std::string milliseconds(RetransmitTimer::Duration d) {
  char text[32];
  const double ms = static_cast<double>(d.count()) / 1000.0;
  std::snprintf(text, sizeof text, ms < 10 ? "%.1f" : "%.0f", ms);
  return text;
}

// "52", "3.1", "0.04", "0.00012": two significant figures at most, never an exponent.
std::string two_figures(double x) {
  if (x < 1e-4) return "less than 0.0001";
  char text[32];
  std::snprintf(text, sizeof text, x >= 10 ? "%.0f" : (x >= 1 ? "%.1f" : "%.2g"), x);
  return text;
}

}  // namespace

std::string TargetLink::silence(MessageType type, const Tally& tally) const {
  const std::string waits = tally.shortest_wait == tally.longest_wait ? milliseconds(tally.longest_wait) + " ms each"
                                                                      : "waiting " + milliseconds(tally.shortest_wait) + " to " +
                                                                            milliseconds(tally.longest_wait) + " ms";
  std::string what = transport_.describe() + " did not answer " + message_type_name(type) + " after " +
                     std::to_string(tally.sends) + " attempts, " + waits + ", " +
                     (tally.heard > 0 ? std::to_string(tally.heard) + " of them bringing bytes but no whole frame"
                                      : std::string("nothing came back"));
  if (tally.met_damage())
    what += " (before that, " + std::to_string(tally.refused + tally.damaged_answers) + " answers refused or damaged)";
  return what + ": is the target running and on this link?";
}

std::string TargetLink::damage(MessageType type, const Tally& tally, std::size_t wire_bytes) const {
  const int answers = tally.refused + tally.damaged_answers;
  std::string what = transport_.describe() + ": no good answer to " + message_type_name(type) + " in " +
                     std::to_string(tally.sends) + " sends: " + std::to_string(answers) + " answers, all refused or damaged (";
  if (tally.refused > 0) {
    what += std::to_string(tally.refused) + " refused by the target:";
    const char* separator = " ";
    for (const auto& [code, count] : tally.refusals) {
      what += separator + std::to_string(count) + " " + protocol::error_code_name(code);
      separator = ", ";
    }
    if (tally.damaged_answers > 0) what += "; ";
  }
  if (tally.damaged_answers > 0) what += std::to_string(tally.damaged_answers) + " arrived damaged";
  what += ")";
  if (tally.timeouts > 0) what += ", " + std::to_string(tally.timeouts) + " drew nothing";
  bool at_least = false;
  const double rate = damage_.rate(&at_least);
  const double whole = std::pow(1 - rate, static_cast<double>(wire_bytes));
  return what + "; the link corrupts " + (at_least ? "at least " : "about ") + two_figures(rate * 1e4) +
         " in 10^4 bytes, so a frame of " + std::to_string(wire_bytes) + " bytes arrives whole " +
         (at_least ? "at most " : "about ") +
         (whole >= 0.01 ? std::to_string(std::lround(whole * 100)) : two_figures(whole * 100)) +
         " % of the time: check the cable, its length and the link's speed";
}

// A transport's error as the link reports it: named by the transport once (most transports'
// messages already begin with their name).
std::string TargetLink::failure(const TransportError& e) const {
  const std::string name = transport_.describe();
  const std::string what = e.what();
  return what.starts_with(name) ? what : name + ": " + what;
}

// Waits for the answer to `sequence`, or until a refusal or a damaged frame says that a resend
// is due (after the bytes already read: the answer may be among them), or the deadline. Bytes after
// the answer stay in pending_ for the next request: nothing read is dropped.
TargetLink::Outcome TargetLink::await(std::uint16_t sequence, Answer& answer, std::chrono::steady_clock::time_point deadline) {
  Outcome outcome;
  bool resend = false;
  for (;;) {
    Arrival a = collect(deadline, !resend);
    outcome.heard = outcome.heard || a.heard;
    switch (a.kind) {
      case Arrival::frame:
        if (a.sequence != sequence) {
          ++stats_.stale_answers;  // an answer to an earlier attempt, or a duplicate
          continue;
        }
        answer = std::move(a.answer);
        outcome.kind = Outcome::answered;
        return outcome;
      case Arrival::refused:
        outcome.kind = Outcome::refused;
        outcome.refusal = a.refusal;
        resend = true;
        continue;
      case Arrival::damaged:
        if (!resend) outcome.kind = Outcome::damaged;
        resend = true;
        continue;
      case Arrival::timed_out: return outcome;  // after a refusal or damage: the bytes read are all fed
    }
  }
}

// The next frame, refusal or damaged frame from the bytes read, reading more until the deadline.
TargetLink::Arrival TargetLink::collect(std::chrono::steady_clock::time_point deadline, bool wait) {
  Arrival arrival;
  for (;;) {
    while (pending_at_ < pending_.size()) {
      const std::uint8_t byte = pending_[pending_at_++];
      ++frame_bytes_;
      const protocol::DecodeStatus status = decoder_.feed(byte);
      const std::size_t frame_bytes = frame_bytes_;
      if (byte == 0) frame_bytes_ = 0;
      if (status == protocol::DecodeStatus::none) continue;
      arrival.wire_bytes = frame_bytes;
      if (status != protocol::DecodeStatus::frame) {
        ++stats_.corrupt_received;  // a damaged answer: a retransmission will bring it again
        damage_.observe(frame_bytes, true);
        arrival.kind = Arrival::damaged;
        return arrival;
      }
      const protocol::Frame& f = decoder_.frame();
      ++stats_.frames_received;
      damage_.observe(frame_bytes, false);
      arrival.sequence = f.header.sequence;
      if (f.header.flags & protocol::kFlagUnsequenced) {
        ++stats_.refusals;  // the target could not read something we sent
        protocol::ErrorReply e{};
        arrival.kind = Arrival::refused;
        arrival.refusal = protocol::decode(f.payload, f.header.length, &e) ? e.code : protocol::ErrorCode::bad_length;
        return arrival;
      }
      arrival.kind = Arrival::frame;
      arrival.answer.type = static_cast<protocol::MessageType>(f.header.type);
      arrival.answer.payload.assign(f.payload, f.payload + f.header.length);
      return arrival;
    }
    if (!wait) return arrival;
    throw_if_interrupted();  // a stop signal: a target with no child to kill (serial, USB) stops here too
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      // A frame begun and not ended by now lost its delimiter: end it here (it may be whole, or
      // is damage), so that the answer to a resend is read on its own rather than joined to it.
      if (frame_bytes_ > 0) {
        pending_.assign(1, 0);
        pending_at_ = 0;
        continue;
      }
      ++stats_.timeouts;
      return arrival;
    }
    pending_.resize(4096);
    pending_at_ = 0;
    std::size_t n = 0;
    try {
      // Rounded up to the next millisecond: the transports wait in whole milliseconds.
      n = transport_.read(pending_, std::chrono::ceil<std::chrono::milliseconds>(deadline - now));
    } catch (const TransportError&) {
      pending_.clear();
      throw;
    }
    pending_.resize(n);
    stats_.bytes_received += n;
    if (n > 0) arrival.heard = true;  // the target is there, though what it sent is not (yet) a frame
  }
}

}  // namespace radbake
