#include "bake/link_report.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "radbake/protocol/messages.h"

namespace radbake::bake {
namespace {

// report.json's keys for the bytes sent per request: the protocol's names in lower case ("begin_scene").
std::string request_key(protocol::MessageType t) {
  std::string key = protocol::message_type_name(t);
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return key;
}

}  // namespace

LinkProjection project_link(std::uint64_t bytes, std::uint64_t round_trips) {
  const double b = static_cast<double>(bytes), r = static_cast<double>(round_trips);
  return {b / kUsbBulkBytesPerSecond + r * kUsbFrameSeconds, b / kHidBytesPerSecond + r * 2 * kUsbFrameSeconds};
}

LinkReport link_report(const LinkStats& before, const LinkStats& after) {
  LinkReport r;
  for (const auto& [type, bytes] : after.bytes_by_request) {
    const auto was = before.bytes_by_request.find(type);
    const std::uint64_t sent = bytes - (was == before.bytes_by_request.end() ? 0 : was->second);
    if (sent > 0) r.bytes_sent_by_request[request_key(type)] = sent;
  }
  r.bytes_sent = after.bytes_sent - before.bytes_sent;
  r.bytes_received = after.bytes_received - before.bytes_received;
  r.frames_sent = after.frames_sent - before.frames_sent;
  r.frames_received = after.frames_received - before.frames_received;
  r.retransmits = after.retransmits - before.retransmits;
  r.timeouts = after.timeouts - before.timeouts;
  r.window = after.window;
  r.most_in_flight = after.most_in_flight;
  r.requests = after.requests - before.requests;
  r.seconds = after.seconds - before.seconds;
  r.projected = project_link(r.bytes_sent + r.bytes_received, r.requests);
  return r;
}

}  // namespace radbake::bake
