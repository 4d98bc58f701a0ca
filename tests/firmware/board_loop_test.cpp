// The boards' one loop (firmware/board/board_loop.h) on a fake port: what a turn does in each
// state (received bytes first, then a running solve's shot, else a wait), the optional hooks,
// and the identity every board's session reports.
#include "board/board_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "version.h"

namespace radbake::fw {
namespace {

constexpr uint16_t kPayload = 128;

// Counts what the loop asked of it; `pending` is what the link holds.
struct FakePort {
  static constexpr size_t kReadBytes = 16;
  std::vector<uint8_t> pending;
  int reads = 0, waits = 0, shots = 0, turns = 0;
  size_t largest_read = 0;

  size_t read(Session&, uint8_t* bytes, size_t capacity) {
    ++reads;
    largest_read = std::max(largest_read, capacity);
    const size_t n = std::min(capacity, pending.size());
    std::copy_n(pending.begin(), n, bytes);  // not memcpy: an empty vector's data() may be null
    pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }
  void wait(Session&) { ++waits; }
  void shot(Session&) { ++shots; }
  void turn_done(Session&) { ++turns; }
};

// Only what the loop needs: no shot, no turn_done.
struct MinimalPort {
  static constexpr size_t kReadBytes = 8;
  int waits = 0;
  size_t read(Session&, uint8_t*, size_t) { return 0; }
  void wait(Session&) { ++waits; }
};

struct BoardLoop : ::testing::Test {
  SessionStorage<4096, kPayload> memory;
  Session session;
  std::vector<uint8_t> sent;

  void SetUp() override {
    session_init(session, board_session_identity("looptest", 0xB0A2D, protocol::LinkKind::uart, 7), memory.memory(1),
                 {this, [](void* self, const uint8_t* bytes, size_t n) {
                    auto& out = static_cast<BoardLoop*>(self)->sent;
                    out.insert(out.end(), bytes, bytes + n);
                  }});
  }
};

TEST_F(BoardLoop, ReceivedBytesGoFirstEvenDuringASolve) {
  FakePort port;
  port.pending.assign(40, 0x55);  // not a frame: the session only buffers it
  session.state = protocol::TargetState::solving;
  board_loop_turn(session, port);
  EXPECT_EQ(port.pending.size(), 40u - FakePort::kReadBytes);
  EXPECT_EQ(port.largest_read, FakePort::kReadBytes);
  EXPECT_EQ(port.shots, 0);
  EXPECT_EQ(port.waits, 0);
  board_loop_turn(session, port);
  board_loop_turn(session, port);
  EXPECT_TRUE(port.pending.empty());
  EXPECT_EQ(port.shots, 0);
  board_loop_turn(session, port);  // nothing left: the solve's turn
  EXPECT_EQ(port.shots, 1);
  EXPECT_EQ(port.waits, 0);
  EXPECT_EQ(port.turns, 4);
}

TEST_F(BoardLoop, WithNothingToDoTheBoardWaits) {
  FakePort port;
  ASSERT_NE(session.state, protocol::TargetState::solving);
  board_loop_turn(session, port);
  EXPECT_EQ(port.reads, 1);
  EXPECT_EQ(port.waits, 1);
  EXPECT_EQ(port.shots, 0);
  EXPECT_EQ(port.turns, 1);
  EXPECT_TRUE(sent.empty());

  MinimalPort minimal;
  board_loop_turn(session, minimal);
  EXPECT_EQ(minimal.waits, 1);
}

TEST_F(BoardLoop, TheIdentityIsTheBoardsNameThisFirmwaresVersionAndTheBuild) {
  EXPECT_EQ(session.identity.firmware_major, kFirmwareMajor);
  EXPECT_EQ(session.identity.firmware_minor, kFirmwareMinor);
  EXPECT_EQ(session.identity.firmware_patch, kFirmwarePatch);
  EXPECT_EQ(session.identity.build_id, 0xB0A2Du);
  EXPECT_EQ(session.identity.link, protocol::LinkKind::uart);
  EXPECT_EQ(session.identity.session, 7u);
  EXPECT_STREQ(session.identity.target_name, "looptest");
}

TEST(SessionIdFrom, NeverZero) {
  EXPECT_EQ(session_id_from(0), 1u);
  EXPECT_EQ(session_id_from(1), 1u);
  EXPECT_EQ(session_id_from(0xFFFFFFFFu), 0xFFFFFFFFu);
  EXPECT_EQ(session_id_from(0xFFFFFFFFu + 1u), 1u);  // a board's next session after a wrap
}

}  // namespace
}  // namespace radbake::fw
