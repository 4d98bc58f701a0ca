#include "radbake/protocol/messages.h"

#include <gtest/gtest.h>

namespace radbake::protocol {
namespace {

struct Named {
  MessageType type;
  const char* name;
};

// The names the host's messages print ("... (sending COLUMN)") and, in lower case, report.json's
// link.bytes_sent_by_request keys.
constexpr Named kNames[] = {
    {MessageType::hello, "HELLO"},
    {MessageType::begin_scene, "BEGIN_SCENE"},
    {MessageType::patches, "PATCHES"},
    {MessageType::column, "COLUMN"},
    {MessageType::solve, "SOLVE"},
    {MessageType::status, "STATUS"},
    {MessageType::read_result, "READ_RESULT"},
    {MessageType::hello_reply, "HELLO_REPLY"},
    {MessageType::ok, "OK"},
    {MessageType::error, "ERROR"},
    {MessageType::status_reply, "STATUS_REPLY"},
    {MessageType::result, "RESULT"},
};

TEST(MessageTypeName, IsTheProtocolsNameForEachType) {
  for (const Named& n : kNames) EXPECT_STREQ(message_type_name(n.type), n.name) << static_cast<int>(n.type);
  EXPECT_STREQ(message_type_name(static_cast<MessageType>(0x42)), "unknown");
}

}  // namespace
}  // namespace radbake::protocol
