#include "bake/link_report.h"

namespace radbake::bake {
namespace {

const char* request_name(protocol::MessageType t) {
  switch (t) {
    case protocol::MessageType::hello: return "hello";
    case protocol::MessageType::begin_scene: return "begin_scene";
    case protocol::MessageType::patches: return "patches";
    case protocol::MessageType::column: return "column";
    case protocol::MessageType::solve: return "solve";
    case protocol::MessageType::status: return "status";
    case protocol::MessageType::read_result: return "read_result";
    default: return "other";
  }
}

}  // namespace

LinkReport link_report(const LinkStats& before, const LinkStats& after) {
  LinkReport r;
  for (const auto& [type, bytes] : after.bytes_by_request) {
    const auto was = before.bytes_by_request.find(type);
    const std::uint64_t sent = bytes - (was == before.bytes_by_request.end() ? 0 : was->second);
    if (sent > 0) r.bytes_sent_by_request[request_name(type)] = sent;
  }
  r.bytes_sent = after.bytes_sent - before.bytes_sent;
  r.bytes_received = after.bytes_received - before.bytes_received;
  r.frames_sent = after.frames_sent - before.frames_sent;
  r.frames_received = after.frames_received - before.frames_received;
  r.retransmits = after.retransmits - before.retransmits;
  r.timeouts = after.timeouts - before.timeouts;
  return r;
}

}  // namespace radbake::bake
