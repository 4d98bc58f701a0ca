// The host's link against a scripted target: what it does with answers a real target would only
// give when something is wrong (another protocol version, silence).
#include "target/target_link.h"

#include <gtest/gtest.h>

#include "support/scripted_target.h"

namespace radbake {
namespace {

using testing::ScriptedTarget;

std::vector<std::uint8_t> hello_reply(std::uint16_t version) {
  protocol::HelloReply h{};
  h.protocol_version = version;
  std::snprintf(h.target_name, sizeof h.target_name, "oldboard");
  h.max_payload = 256;
  h.session = 77;
  std::vector<std::uint8_t> p(64);
  p.resize(protocol::encode(h, p.data(), p.size()));
  return p;
}

TEST(TargetLink, ATargetOfAnotherProtocolVersionIsRefusedByNameWithWhatToDo) {
  ScriptedTarget target;
  target.answers.push_back({protocol::MessageType::hello_reply, hello_reply(protocol::kProtocolVersion + 1)});
  TargetLink link(target);
  try {
    link.handshake();
    FAIL() << "a protocol mismatch was accepted";
  } catch (const LinkError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'oldboard'"), std::string::npos) << what;
    EXPECT_NE(what.find("version " + std::to_string(protocol::kProtocolVersion + 1)), std::string::npos) << what;
    EXPECT_NE(what.find("update"), std::string::npos) << what;
  }
}

TEST(TargetLink, ATargetFromBeforeTheWindowRefusesOurHelloAndIsNamedWithItsVersion) {
  ScriptedTarget target;  // a protocol-2 board: it answers a HELLO of 3 with bad_version, value 2
  std::vector<std::uint8_t> refusal(16);
  refusal.resize(protocol::encode(protocol::ErrorReply{protocol::ErrorCode::bad_version, 3, 2}, refusal.data(), refusal.size()));
  target.answers.push_back({protocol::MessageType::error, refusal});
  TargetLink link(target);
  try {
    link.handshake();
    FAIL() << "a protocol-2 target was accepted";
  } catch (const LinkError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.describe() + " speaks protocol version 2, this host speaks 3"), std::string::npos) << what;
    EXPECT_NE(what.find("flash firmware built from this release"), std::string::npos) << what;
  }
}

TEST(TargetLink, SilenceEndsAfterTheStatedAttemptsWithAClearError) {
  ScriptedTarget target;  // no answers at all
  TargetLink link(target, {std::chrono::milliseconds(1), 4});
  try {
    link.handshake();
    FAIL() << "no answer was taken for one";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("did not answer HELLO after 4 attempts"), std::string::npos) << e.what();
  }
  EXPECT_EQ(target.frames_seen, 4);
  EXPECT_EQ(link.stats().retransmits, 3u);
  EXPECT_EQ(link.stats().timeouts, 4u);
}

// A board that vanishes after a number of writes, or on the next read; its messages begin with
// its name, as the USB and HID transports' do.
class VanishingTarget : public Transport {
 public:
  bool vanish_on_write = true;
  std::string describe() const override { return "usb:1209:0002:X"; }
  void write(std::span<const std::uint8_t>) override {
    if (vanish_on_write) throw TransportError(TransportError::Kind::gone, "usb:1209:0002:X: bulk OUT: LIBUSB_ERROR_NO_DEVICE");
  }
  std::size_t read(std::span<std::uint8_t>, std::chrono::milliseconds) override {
    throw TransportError(TransportError::Kind::gone, "usb:1209:0002:X: bulk IN: LIBUSB_ERROR_NO_DEVICE");
  }
};

std::string link_error_of(VanishingTarget& target) {
  TargetLink link(target);
  try {
    link.handshake();
  } catch (const LinkError& e) {
    return e.what();
  }
  ADD_FAILURE() << "a vanished board answered";
  return {};
}

TEST(TargetLink, AVanishedBoardIsNamedOnceWithTheRequestItWasGivenOrAnswering) {
  VanishingTarget target;
  EXPECT_EQ(link_error_of(target), "usb:1209:0002:X: bulk OUT: LIBUSB_ERROR_NO_DEVICE (sending HELLO)");
  target.vanish_on_write = false;
  EXPECT_EQ(link_error_of(target), "usb:1209:0002:X: bulk IN: LIBUSB_ERROR_NO_DEVICE (awaiting the answer to HELLO)");
}

}  // namespace
}  // namespace radbake
