// The window (target/column_window.h, protocol/messages.h): a streaming solve's COLUMN runs in
// flight several at a time over the emulator board, bit-identical to the core in-process whatever
// the window, through whole-frame faults too.
#include "target/column_window.h"

#include <gtest/gtest.h>

#include "analytic/analytic_scenes.h"
#include "fixed/fixed_solve.h"
#include "support/faulty_transport.h"
#include "support/identical_solves.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"

namespace radbake {
namespace {

constexpr double kTolerance = 1e-6;

RemoteSolveOptions limits() {
  RemoteSolveOptions o;
  o.tolerance = kTolerance;
  o.max_shots = 100000;
  return o;
}

FixedSolveResult in_process(const QuantisedScene& q) {
  FixedSolveOptions o;
  o.tolerance = kTolerance;
  o.max_shots = 100000;
  o.lookahead = true;
  return solve_fixed(q, o);
}

LinkOptions with_window(std::uint8_t window, LinkOptions o = {}) {
  o.window = window;
  return o;
}

TEST(ColumnWindow, TheSolveIsBitIdenticalWhateverTheWindowAndTheWindowIsUsed) {
  const QuantisedScene q = quantise(asymmetric_scene(120, 3, 5));  // 120 RGB patches stream at 16k
  const FixedSolveResult local = in_process(q);
  for (const std::uint8_t window : {1, 2, 4, 8, 32}) {
    EmulatorTransport emulator({"--profile", "16k"});
    TargetLink link(emulator, with_window(window));
    EXPECT_EQ(link.handshake().window, protocol::kMaxWindow);  // the emulator's pipe: the most
    EXPECT_EQ(link.window(), window);                          // the smaller of the two
    RemoteScene remote(link, q, TargetMode::streaming);
    test_support::expect_identical_solves(remote.solve(limits()), local);
    EXPECT_EQ(link.stats().window, window);
    // A column of 120 patches is one run (240 bytes, under a 512-byte payload): the shooter's and
    // the following one's are in flight together.
    EXPECT_LE(link.stats().most_in_flight, window);
    if (window == 1) EXPECT_EQ(link.stats().most_in_flight, 1u);
    else EXPECT_GE(link.stats().most_in_flight, 2u) << int{window};
    EXPECT_EQ(link.stats().retransmits, 0u) << int{window};
    EXPECT_EQ(link.stats().timeouts, 0u) << int{window};
  }
}

TEST(ColumnWindow, RunsSmallerThanAColumnFillAWideWindow) {
  // 400 one-channel patches, dense: a column is 800 bytes, two runs of 512-byte payloads, so the
  // shooter's and the following one's make four in flight.
  const QuantisedScene q = quantise(asymmetric_scene(400, 1, 7));
  const FixedSolveResult local = in_process(q);
  EmulatorTransport emulator({"--profile", "16k"});
  TargetLink link(emulator, with_window(8));
  link.handshake();
  RemoteScene remote(link, q, TargetMode::streaming, ColumnEncoding::dense);
  test_support::expect_identical_solves(remote.solve(limits()), local);
  EXPECT_GE(link.stats().most_in_flight, 3u);
}

TEST(ColumnWindow, WholeFrameFaultsAtOnePercentGiveTheBitIdenticalSolveAtEveryWindow) {
  const QuantisedScene q = quantise(asymmetric_scene(100, 3, 9));
  const FixedSolveResult local = in_process(q);
  for (const std::uint8_t window : {1, 8, 32}) {
    EmulatorTransport emulator({"--profile", "16k"});
    testing::FaultyTransport faulty(emulator, {0.01, 0.01, 0.01, 0.01, 0.01}, 4321 + window);
    TargetLink link(faulty, with_window(window, {std::chrono::milliseconds(40), 20}));
    link.handshake();
    test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::streaming, limits()), local);
    const testing::FaultCounts& c = faulty.counts();
    for (int n : {c.dropped, c.corrupted, c.duplicated, c.delayed, c.truncated}) EXPECT_GT(n, 0) << int{window};
    EXPECT_GT(link.stats().retransmits, 0u) << int{window};
  }
}

TEST(ColumnWindow, StatusOfRefusesAShooterOutsideTheScene) {
  protocol::StatusReply s{};
  s.state = protocol::TargetState::need_column;
  s.shooter = 10;
  s.following = protocol::kNoPatch;
  Answer a{protocol::MessageType::status_reply, std::vector<std::uint8_t>(protocol::kStatusReplyBytes)};
  ASSERT_EQ(protocol::encode(s, a.payload.data(), a.payload.size()), protocol::kStatusReplyBytes);  // the size stated
  EXPECT_EQ(status_of(a, 11).shooter, 10);
  EXPECT_THROW(status_of(a, 10), LinkError);
}

}  // namespace
}  // namespace radbake
