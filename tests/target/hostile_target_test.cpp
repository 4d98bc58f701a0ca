// A board that is broken or hostile, as fuzz_link plays one: what it says in HELLO and STATUS
// must not crash, hang or corrupt the host. Each test is an input fuzz_link found, as a script.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "support/scripted_target.h"
#include "target/remote_solve.h"
#include "target/target_link.h"

namespace radbake {
namespace {

using protocol::MessageType;
using testing::ScriptedTarget;

protocol::HelloReply hello(const char* name = "board", std::uint16_t max_payload = 256) {
  protocol::HelloReply h{};
  h.protocol_version = protocol::kProtocolVersion;
  std::strncpy(h.target_name, name, sizeof h.target_name - 1);
  h.arena_bytes = 12288;
  h.max_channels = 3;
  h.max_payload = max_payload;
  h.session = 77;
  return h;
}

template <typename Message>
std::vector<std::uint8_t> encoded(const Message& m) {
  std::vector<std::uint8_t> p(64);
  p.resize(protocol::encode(m, p.data(), p.size()));
  return p;
}

// Two patches, one channel, every field filled.
QuantisedScene two_patches() {
  QuantisedScene q;
  q.patch_count = 2;
  q.channel_count = 1;
  q.area = {100, 100};
  q.reflectance = {0x8000, 0x8000};
  q.emission = {1000, 0};
  q.mantissa = {0, 0x1000, 0x1000, 0};
  q.shift = {4, 4};
  q.radiosity_scale = 1;
  return q;
}

TEST(HostileTarget, HelloNameBytesThatAreNotPrintableAsciiAreReplaced) {
  // An escape sequence and a byte that is not UTF-8: the name reaches terminals and JSON reports
  // (whose writer throws on invalid UTF-8, so a bake would have failed writing its report).
  ScriptedTarget target;
  target.answers.push_back({MessageType::hello_reply, encoded(hello("\x1b[2Jbad\xff\x01name"))});
  TargetLink link(target);
  EXPECT_STREQ(link.handshake().target_name, "?[2Jbad??name");
  EXPECT_STREQ(link.target().target_name, "?[2Jbad??name");
}

TEST(HostileTarget, AFrameTooSmallForOneRecordIsRefusedByName) {
  // 8-byte payloads hold no PATCHES record: the upload's runs were empty and never ended.
  EXPECT_THROW(
      {
        try {
          choose_mode(hello("tiny", 8), 2, 1, TargetMode::automatic);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "target 'tiny' takes payloads of 8 bytes; a scene of 1 channels needs at least 14");
          throw;
        }
      },
      std::runtime_error);
  EXPECT_NO_THROW(choose_mode(hello("tiny", 14), 2, 1, TargetMode::automatic));
  EXPECT_THROW(choose_mode(hello("tiny", 25), 2, 3, TargetMode::automatic), std::runtime_error);  // 3 channels: 26
  EXPECT_NO_THROW(choose_mode(hello("tiny", 26), 2, 3, TargetMode::automatic));
}

TEST(HostileTarget, AStatusAskingForAColumnOutsideTheSceneIsALinkError) {
  // Streaming sends the column STATUS asks for: shooter 7 of 2 patches read past the matrix.
  for (const bool as_following : {false, true}) {
    ScriptedTarget target;
    target.answers.push_back({MessageType::hello_reply, encoded(hello())});
    target.answers.push_back({MessageType::ok, {}});  // BEGIN_SCENE
    target.answers.push_back({MessageType::ok, {}});  // PATCHES
    protocol::StatusReply s{};
    s.state = protocol::TargetState::need_column;
    s.shooter = as_following ? 0 : 7;
    s.following = as_following ? 7 : protocol::kNoPatch;
    s.shooter_received = as_following ? 2 : 0;
    target.answers.push_back({MessageType::status_reply, encoded(s)});
    TargetLink link(target, {std::chrono::milliseconds(1), 1});
    link.handshake();
    const QuantisedScene q = two_patches();
    RemoteScene remote(link, q, TargetMode::streaming);
    try {
      remote.solve({});
      FAIL() << "a solve asking for column 7 of 2 went on";
    } catch (const LinkError& e) {
      EXPECT_EQ(std::string(e.what()), as_following ? "STATUS_REPLY names shooter 0, following 7, in a scene of 2 patches"
                                                    : "STATUS_REPLY names shooter 7, following 65535, in a scene of 2 patches");
    }
    EXPECT_EQ(target.frames_seen, 4);  // HELLO, BEGIN_SCENE, PATCHES, SOLVE: no COLUMN sent
  }
}

}  // namespace
}  // namespace radbake
