// The firmware images under qemu-system-arm, driven exactly as a board is: each solves scenes
// bit-identically to the emulator board with the same capacity (the M3 is the 64k profile, the
// M0 the 16k profile, so both pick the same mode), the M0 falls back to streaming, damaged
// frames sent to the real image are refused and recovered from, and QEMU never outlives its
// launcher. Skipped, saying why, only when QEMU or an image is missing (scripts/test builds them).
#include "target/qemu_target.h"
#include "support/identical_solves.h"
#include "support/missing_tool.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "fixed/fixed_solve.h"
#include "radbake/protocol/frame.h"
#include "analytic/analytic_scenes.h"
#include "target/emulator_transport.h"
#include "target/remote_gather.h"
#include "target/remote_solve.h"

namespace radbake {
namespace {

using protocol::SolveMode;

struct Case {
  const char* board;
  const char* profile;  // the emulator's profile with the same arena and payload
};
constexpr Case kCases[] = {{"m3", "64k"}, {"microbit", "16k"}};

// Why this machine cannot run the board's image, or empty.
std::string missing(const char* board) {
  const QemuBoard* b = find_qemu_board(board);
  if (b == nullptr) return std::string("no board ") + board;
  if (::access(qemu_image_path(*b).c_str(), R_OK) != 0)
    return "no image at " + qemu_image_path(*b) + " (cmake --preset " + b->folder + " && cmake --build --preset " + b->folder +
           ")";
  if (::system("qemu-system-arm --version >/dev/null 2>&1") != 0) return "qemu-system-arm is not installed";
  return "";
}

#define SKIP_WITHOUT(board) RADBAKE_SKIP_FOR_MISSING_TOOL(missing(board))

// A streaming solve makes a round trip over the emulated UART per shot, so the tolerance is what
// keeps it within seconds; it is the same on both sides of every comparison.
RemoteSolveOptions options() {
  RemoteSolveOptions o;
  o.tolerance = 1e-3;
  o.max_shots = 20000;
  return o;
}

// The emulator's answer for the same inputs and capacity.
FixedSolveResult on_emulator(const QuantisedScene& q, const char* profile, SolveMode* mode) {
  EmulatorTransport emulator({"--profile", profile});
  TargetLink link(emulator);
  link.handshake();
  RemoteScene remote(link, q);
  *mode = remote.mode();
  return remote.solve(options());
}

// The Cornell-box colours in a unit cube (six patches, Howell's exact factors): fits everywhere.
QuantisedScene cornell_cube() {
  return quantise(
      cube_room(3, {0.63, 0.06, 0.04, 0.14, 0.45, 0.09, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73},
                {0, 0, 0, 0, 0, 0, 0, 0, 0, 12, 12, 12, 0, 0, 0, 0, 0, 0}));
}

TEST(QemuTarget, EachImageSolvesTheCornellCubeBitIdenticallyToTheEmulator) {
  for (const Case& c : kCases) {
    SKIP_WITHOUT(c.board);
    const QuantisedScene q = cornell_cube();
    SolveMode emulator_mode{};
    const FixedSolveResult expected = on_emulator(q, c.profile, &emulator_mode);
    QemuMachine machine(QemuTarget{c.board});
    TargetLink link(machine);
    const protocol::HelloReply& hello = link.handshake();
    EXPECT_EQ(std::string(hello.target_name), std::string("qemu-") + c.board);
    EXPECT_EQ(hello.link, protocol::LinkKind::uart);
    const FixedSolveResult got = solve_on_target(link, q, TargetMode::automatic, options());
    test_support::expect_identical_solves(got, expected);
    EXPECT_EQ(got.report.stop, fw::StopReason::converged) << c.board;
  }
}

TEST(QemuTarget, SceneTooBigForResidentStreamsOnTheM0AndStaysResidentOnTheM3) {
  // 72 RGB patches: 72·40 + 72²·2 bytes need 13.2 KiB resident: beyond the M0's 12 KiB arena,
  // within the M3's 56 KiB.
  const QuantisedScene q = quantise(asymmetric_scene(72, 3, 11));
  for (const auto& [c, expected_mode] : {std::pair{kCases[0], SolveMode::resident}, std::pair{kCases[1], SolveMode::streaming}}) {
    SKIP_WITHOUT(c.board);
    SolveMode emulator_mode{};
    const FixedSolveResult expected = on_emulator(q, c.profile, &emulator_mode);
    EXPECT_EQ(emulator_mode, expected_mode) << c.board;
    QemuMachine machine(QemuTarget{c.board});
    TargetLink link(machine, {std::chrono::milliseconds(2000), 8});  // QEMU is slow on a loaded machine
    link.handshake();
    RemoteScene remote(link, q);
    EXPECT_EQ(remote.mode(), expected_mode) << c.board;
    test_support::expect_identical_solves(remote.solve(options()), expected);
  }
}

// Damages chosen frames from the host: the first one corrupted (one bit), the second truncated
// (its second half lost, the delimiter kept), everything after passed untouched.
class DamageFirstFrames : public Transport {
 public:
  explicit DamageFirstFrames(Transport& inner) : inner_(inner) {}
  int corrupted = 0, truncated = 0;
  std::string describe() const override { return inner_.describe() + " (damaged)"; }
  void write(std::span<const std::uint8_t> bytes) override {
    std::vector<std::uint8_t> frame(bytes.begin(), bytes.end());
    if (frames_ == 0) {
      frame[frame.size() / 2] ^= 0x10;
      if (frame[frame.size() / 2] == 0) frame[frame.size() / 2] = 0x10;  // never a delimiter
      ++corrupted;
    } else if (frames_ == 1) {
      frame.erase(frame.begin() + static_cast<std::ptrdiff_t>(frame.size() / 2), frame.end() - 1);
      ++truncated;
    }
    ++frames_;
    inner_.write(frame);
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override { return inner_.read(out, timeout); }

 private:
  Transport& inner_;
  int frames_ = 0;
};

TEST(QemuTarget, ACorruptedAndATruncatedFrameAreRefusedByTheImageAndRecoveredFrom) {
  for (const Case& c : kCases) {
    SKIP_WITHOUT(c.board);
    const QuantisedScene q = cornell_cube();
    SolveMode mode{};
    const FixedSolveResult expected = on_emulator(q, c.profile, &mode);
    QemuMachine machine(QemuTarget{c.board});
    DamageFirstFrames damaged(machine);
    TargetLink link(damaged, {std::chrono::milliseconds(3000), 8});  // a refusal, never a timeout, must bring the resend
    link.handshake();                                                // its first two sends are the damaged frames
    EXPECT_EQ(damaged.corrupted, 1);
    EXPECT_EQ(damaged.truncated, 1);
    // Both were refused by the image with an ERROR (not ignored until a timeout), and resent.
    EXPECT_EQ(link.stats().refusals, 2u) << c.board;
    EXPECT_EQ(link.stats().retransmits, 2u) << c.board;
    EXPECT_EQ(link.stats().timeouts, 0u) << c.board;
    test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::automatic, options()), expected);
  }
}

TEST(QemuTarget, EveryBootHasItsOwnSession) {
  SKIP_WITHOUT("m3");
  std::uint32_t sessions[2] = {};
  for (std::uint32_t& session : sessions) {
    QemuMachine machine(QemuTarget{"m3"});
    TargetLink link(machine);
    session = link.handshake().session;
  }
  EXPECT_NE(sessions[0], sessions[1]);
  EXPECT_NE(sessions[0], 0u);
}

TEST(QemuTarget, QemuIsReapedWhenTheLauncherGoesAndAKilledMachineIsAClearError) {
  SKIP_WITHOUT("m3");
  pid_t pid = -1;
  {
    QemuMachine machine(QemuTarget{"m3"});
    pid = machine.pid();
    ASSERT_GT(pid, 0);
    EXPECT_EQ(::kill(pid, 0), 0);
    TargetLink link(machine, {std::chrono::milliseconds(2000), 3});
    link.handshake();
    machine.kill();
    EXPECT_THROW(link.request(protocol::MessageType::status, {}), LinkError);
  }
  EXPECT_EQ(::kill(pid, 0), -1);  // reaped, not a zombie
  EXPECT_EQ(errno, ESRCH);
}

TEST(QemuTarget, UnknownBoardsAndMissingImagesAreRefusedByName) {
  try {
    QemuMachine machine(QemuTarget{"pdp11"});
    FAIL() << "an unknown board was launched";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("qemu:m3, qemu:microbit"), std::string::npos) << e.what();
  }
  QemuOptions o;
  o.image = "/nonexistent/radbake-qemu-m3.elf";
  try {
    QemuMachine machine(QemuTarget{"m3"}, o);
    FAIL() << "a missing image was launched";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), TransportError::Kind::not_found);
    EXPECT_NE(std::string(e.what()).find("cmake --preset qemu-m3"), std::string::npos) << e.what();
  }
}

// The final gather of a two-level solve (protocol/gather.h) on each image: bit-identical to the
// emulator's with the same capacity: rows of 260 patches go whole on the M3 (1,024-byte payload,
// as zero runs) and in pieces on the M0 (512).
TEST(QemuTarget, EachImageGathersElementRowsBitIdenticallyToTheEmulator) {
  for (const Case& c : kCases) {
    SKIP_WITHOUT(c.board);
    const QuantisedScene q = quantise(asymmetric_scene(260, 1, 2));
    // The gather is what is compared: a short solve (the same on both sides) gives it radiosities.
    RemoteSolveOptions gather_solve = options();
    gather_solve.tolerance = 3e-2;
    QuantisedRows rows;
    rows.element_count = 40;
    rows.patch_count = q.patch_count;
    rows.channel_count = 1;
    for (std::uint32_t e = 0; e < rows.element_count; ++e) {
      rows.shift.push_back(static_cast<std::uint8_t>(20 + e % 5));
      rows.reflectance.push_back(static_cast<std::uint16_t>(0xFFBE - 97 * e));  // from ρ 0.999 down
      rows.emission.push_back(e % 3 == 0 ? 1000u * e : 0u);
      for (std::uint16_t s = 0; s < rows.patch_count; ++s)
        rows.mantissa.push_back(static_cast<std::uint16_t>((s * 7 + e) % 5 == 0 ? 0 : (s * 131 + e * 17) % 4000));
    }
    GatherResult expected;
    {
      EmulatorTransport emulator({"--profile", c.profile});
      TargetLink link(emulator);
      link.handshake();
      solve_on_target(link, q, TargetMode::automatic, gather_solve);
      expected = gather_on_target(link, rows);
    }
    QemuMachine machine(QemuTarget{c.board});
    TargetLink link(machine);
    link.handshake();
    solve_on_target(link, q, TargetMode::automatic, gather_solve);
    const GatherResult got = gather_on_target(link, rows);
    EXPECT_EQ(got.radiosity_lsb, expected.radiosity_lsb) << c.board;
    EXPECT_EQ(got.saturations, expected.saturations) << c.board;
  }
}

}  // namespace
}  // namespace radbake
