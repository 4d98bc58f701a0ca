// The host driving the emulator board through the protocol: both modes, bit-identical to the
// core run in-process, through injected faults, a killed target, a reset target and a material
// change that must not resend form factors.
#include "target/remote_solve.h"

#include <gtest/gtest.h>

#include <chrono>

#include "fixed/fixed_solve.h"
#include "formfactor/raycast/raycast.h"
#include "radbake/protocol/cobs.h"
#include "analytic/analytic_scenes.h"
#include "support/identical_solves.h"
#include "support/faulty_transport.h"
#include "target/emulator_transport.h"
#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"

namespace radbake {
namespace {

using protocol::SolveMode;

QuantisedScene scene(int n, int channels, std::uint32_t seed = 5) { return quantise(asymmetric_scene(n, channels, seed)); }

constexpr double kTolerance = 1e-6;

RemoteSolveOptions limits(double tolerance = kTolerance, std::uint32_t max_shots = 100000, bool lookahead = true) {
  RemoteSolveOptions o;
  o.tolerance = tolerance;
  o.max_shots = max_shots;
  o.lookahead = lookahead;
  return o;
}

// The in-process twin of a target solve with the same options.
FixedSolveResult in_process(const QuantisedScene& q, bool lookahead = true) {
  FixedSolveOptions o;
  o.tolerance = kTolerance;
  o.max_shots = 100000;
  o.lookahead = lookahead;
  return solve_fixed(q, o);
}

TEST(RemoteSolve, BothModesOverPipesAreBitIdenticalToTheCoreInProcess) {
  const QuantisedScene q = scene(100, 3);  // 100 RGB patches: resident at 264k, streaming at 16k
  for (bool lookahead : {true, false}) {
    const FixedSolveResult local = in_process(q, lookahead);
    for (const auto& [profile, mode, expected] : {std::tuple{"264k", TargetMode::automatic, SolveMode::resident},
                                                  std::tuple{"16k", TargetMode::automatic, SolveMode::streaming},
                                                  std::tuple{"264k", TargetMode::streaming, SolveMode::streaming}}) {
      EmulatorTransport emulator({"--profile", profile});
      TargetLink link(emulator);
      link.handshake();
      RemoteScene remote(link, q, mode);
      EXPECT_EQ(remote.mode(), expected) << profile;
      test_support::expect_identical_solves(remote.solve(limits(kTolerance, 100000, lookahead)), local);
      EXPECT_EQ(link.stats().retransmits, 0u);
    }
  }
}

TEST(RemoteSolve, StreamingWithLookaheadSendsTheFollowingColumnWhileTheTargetShoots) {
  const QuantisedScene q = scene(100, 1);
  for (bool lookahead : {true, false}) {
    EmulatorTransport emulator({"--profile", "16k"});
    TargetLink link(emulator);
    link.handshake();
    RemoteScene remote(link, q, TargetMode::streaming);
    const FixedSolveResult result = remote.solve(limits(kTolerance, 100000, lookahead));
    test_support::expect_identical_solves(result, in_process(q, lookahead));
    // How many columns go ahead depends on timing (a target faster than the round trip shoots a
    // column it already holds and then asks for the next); at least the second shooter's does,
    // since the target answers the first column before shooting it. Without lookahead, none.
    if (lookahead) EXPECT_GE(remote.runs_sent_ahead(), 1u);
    else EXPECT_EQ(remote.runs_sent_ahead(), 0u);
  }
}

TEST(RemoteSolve, OverAPseudoTerminalAndOverTcpBothModesAreBitIdentical) {
  const QuantisedScene q = scene(100, 3);
  const FixedSolveResult local = in_process(q);
  for (const char* profile : {"264k", "16k"}) {
    {
      AnnouncedEmulator emulator("pty", {"--profile", profile});
      SerialTransport tty(SerialTarget{emulator.where()});
      TargetLink link(tty);
      EXPECT_EQ(link.handshake().link, protocol::LinkKind::uart);
      test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::automatic, limits()), local);
    }
    {
      AnnouncedEmulator emulator("tcp:0", {"--profile", profile});
      TcpTransport tcp(TcpTarget{"127.0.0.1", static_cast<std::uint16_t>(std::stoi(emulator.where()))});
      TargetLink link(tcp);
      EXPECT_EQ(link.handshake().link, protocol::LinkKind::byte_stream);
      test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::automatic, limits()), local);
    }
  }
}

TEST(RemoteSolve, HandshakeNamesTheTargetAndItsCapacity) {
  EmulatorTransport emulator({"--profile", "16k"});
  TargetLink link(emulator);
  const protocol::HelloReply& hello = link.handshake();
  EXPECT_STREQ(hello.target_name, "emulator");
  EXPECT_EQ(hello.protocol_version, protocol::kProtocolVersion);
  EXPECT_EQ(hello.arena_bytes, 12u * 1024);
  EXPECT_EQ(hello.max_payload, 512);
  EXPECT_NE(hello.session, 0u);
}

TEST(RemoteSolve, ModeFollowsCapacityAndRefusesWhatCannotFit) {
  EmulatorTransport emulator({"--profile", "16k"});
  TargetLink link(emulator);
  const protocol::HelloReply hello = link.handshake();
  EXPECT_EQ(choose_mode(hello, 40, 3, TargetMode::automatic), SolveMode::resident);  // 40·40·2 + 40·40 < 12 KiB
  EXPECT_EQ(choose_mode(hello, 100, 3, TargetMode::automatic), SolveMode::streaming);
  EXPECT_THROW(choose_mode(hello, 100, 3, TargetMode::resident), std::runtime_error);
  try {
    choose_mode(hello, 400, 3, TargetMode::automatic);  // 400 · 42 bytes > 12 KiB
    FAIL() << "400 RGB patches accepted by a 12 KiB arena";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("12288"), std::string::npos) << e.what();
  }
}

TEST(RemoteSolve, InjectedFaultsStillGiveTheBitIdenticalResult) {
  const QuantisedScene q = scene(48, 3, 9);
  const FixedSolveResult local = in_process(q);
  for (const char* profile : {"264k", "16k"}) {
    EmulatorTransport emulator({"--profile", profile});
    testing::FaultyTransport faulty(emulator, {0.02, 0.02, 0.02, 0.02, 0.02}, 1234);
    TargetLink link(faulty, {std::chrono::milliseconds(40), 20});
    link.handshake();
    test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::automatic, limits()), local);
    const testing::FaultCounts& c = faulty.counts();
    // Every kind of fault happened, at about the rate asked for, and was recovered from.
    for (int n : {c.dropped, c.corrupted, c.duplicated, c.delayed, c.truncated}) EXPECT_GE(n, c.frames / 100) << profile;
    EXPECT_GT(link.stats().retransmits, 0u);
  }
}

TEST(RemoteSolve, AKilledTargetGivesAClearErrorNotAHang) {
  const QuantisedScene q = scene(150, 3);
  EmulatorTransport emulator({"--profile", "16k"});  // streaming: the host is busy serving columns
  TargetLink link(emulator, {std::chrono::milliseconds(200), 5});
  link.handshake();
  RemoteScene remote(link, q);
  RemoteSolveOptions options = limits(1e-9);
  int statuses = 0;
  options.progress = [&](const protocol::StatusReply&) {
    if (++statuses == 10) emulator.kill();
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    remote.solve(options);
    FAIL() << "the solve finished without its target";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("exited"), std::string::npos) << e.what();
  }
  // A dead pipe is noticed at once; at worst it would take every attempt's timeout.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(200 * 5));
}

// A link whose far end can be replaced, as a board that reboots comes back on the same port.
class Reconnectable : public Transport {
 public:
  explicit Reconnectable(std::vector<std::string> args)
      : args_(std::move(args)), inner_(std::make_unique<EmulatorTransport>(args_)) {}
  void reboot() { inner_ = std::make_unique<EmulatorTransport>(args_); }
  std::string describe() const override { return inner_->describe(); }
  void write(std::span<const std::uint8_t> b) override { inner_->write(b); }
  std::size_t read(std::span<std::uint8_t> o, std::chrono::milliseconds t) override { return inner_->read(o, t); }

 private:
  std::vector<std::string> args_;
  std::unique_ptr<EmulatorTransport> inner_;
};

TEST(RemoteSolve, ATargetThatResetsIsDetectedAndTheSessionRestarted) {
  const QuantisedScene q = scene(40, 1);
  const FixedSolveResult local = in_process(q);
  Reconnectable target({"--profile", "264k"});
  TargetLink link(target);
  link.handshake();
  RemoteScene before(link, q);  // uploaded to the first boot
  target.reboot();
  EXPECT_THROW(before.solve(limits()), TargetResetError);
  target.reboot();
  test_support::expect_identical_solves(solve_on_target(link, q, TargetMode::automatic, limits()), local);
}

TEST(RemoteSolve, AMaterialChangeOnAResidentTargetSendsNoFormFactors) {
  RadiosityProblem p = asymmetric_scene(50, 3, 3);
  const QuantisedScene first = quantise(p);
  EmulatorTransport emulator({"--profile", "264k"});
  TargetLink link(emulator);
  link.handshake();
  RemoteScene remote(link, first);
  ASSERT_EQ(remote.mode(), SolveMode::resident);
  test_support::expect_identical_solves(remote.solve(limits()), in_process(first));

  for (double& r : p.reflectance) r *= 0.8;
  p.emission[1] = 2.5;
  QuantisedScene second = quantise(p);
  // Same geometry, same scales: only the materials differ.
  ASSERT_EQ(second.mantissa, first.mantissa);
  const auto column_bytes = link.stats().bytes_by_request.at(protocol::MessageType::column);
  const auto patch_bytes = link.stats().bytes_by_request.at(protocol::MessageType::patches);
  remote.update_materials(second);
  test_support::expect_identical_solves(remote.solve(limits()), in_process(second));
  EXPECT_EQ(link.stats().bytes_by_request.at(protocol::MessageType::column), column_bytes);
  EXPECT_EQ(link.stats().bytes_by_request.at(protocol::MessageType::patches), 2 * patch_bytes);
  EXPECT_GE(column_bytes, 50u * 50u * 2u);  // the matrix, which the re-solve did not send again
}

// An occluded scene from real form factors: two facing unit plates at distance 1, each cut into
// k × k patches, a square occluder of half their side midway. Half of every column is 0 (its own
// plate, in one run of k² entries) and pairs behind the occluder's middle are hidden.
RadiosityProblem occluded_plates(int k) {
  FormFactorScene scene;
  const auto square = [](double x0, double y0, double side, double z, bool up) {
    PatchPolygon p;
    p.vertices = {{x0, y0, z}, {x0 + side, y0, z}, {x0 + side, y0 + side, z}, {x0, y0 + side, z}};
    if (!up) std::swap(p.vertices[1], p.vertices[3]);
    p.normal = {0, 0, up ? 1.0 : -1.0};
    p.centroid = {x0 + side / 2, y0 + side / 2, z};
    p.area = side * side;
    return p;
  };
  for (const bool floor : {true, false})
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
        scene.patches.push_back(square(a / double(k), b / double(k), 1.0 / k, floor ? 0.0 : 1.0, floor));
  scene.occluders.push_back(square(0.25, 0.25, 0.5, 0.5, true));
  formfactor::RaycastOptions options;
  options.samples_per_pair = 4;
  const FormFactorMatrix f = formfactor::raycast_form_factors(scene, options);
  RadiosityProblem p;
  p.patch_count = f.patch_count;
  p.form_factors = f.values;
  for (const PatchPolygon& patch : scene.patches) p.area.push_back(patch.area);
  p.reflectance.assign(p.area.size(), 0.6);
  p.emission.assign(p.area.size(), 0.0);
  p.emission[0] = 1.0;
  p.validate();
  return p;
}

TEST(RemoteSolve, ZeroRunsGiveTheBitIdenticalSolveOfAnOccludedScene) {
  const RadiosityProblem p = occluded_plates(8);
  for (int bits : {16, 8}) {
    const QuantisedScene q = quantise(p, {bits, 30});
    ASSERT_GT(q.zero_fraction, 0.5) << bits;  // its own plate, and hidden pairs
    const FixedSolveResult local = in_process(q);
    for (const char* profile : {"264k", "16k"}) {
      for (ColumnEncoding encoding : {ColumnEncoding::smallest, ColumnEncoding::dense}) {
        EmulatorTransport emulator({"--profile", profile});
        TargetLink link(emulator);
        link.handshake();
        RemoteScene remote(link, q, TargetMode::automatic, encoding);
        test_support::expect_identical_solves(remote.solve(limits()), local);
      }
    }
  }
}

// Column bytes of a resident upload, and the frames it took in all.
struct Upload {
  std::uint64_t column_bytes;
  std::uint64_t frames;
};

Upload upload(const QuantisedScene& q, ColumnEncoding encoding) {
  EmulatorTransport emulator({"--profile", "264k"});
  TargetLink link(emulator);
  link.handshake();
  RemoteScene remote(link, q, TargetMode::resident, encoding);
  return {link.stats().bytes_by_request.at(protocol::MessageType::column), link.stats().frames_sent};
}

// What the zeros must save at least, column by column (each column one COLUMN run here: 128
// entries, well within a 4096-byte payload): 2 bytes for every zero, less one 2-byte record header
// for every run of zeros and one for the column's start, and less the most that COBS can add to a
// frame of the dense run's size; a column whose zeros cannot pay for their records goes dense and
// saves nothing. Nothing here comes from the encoder.
TEST(RemoteSolve, ZeroRunsCutTheBytesOfAnOccludedUploadByWhatItsZerosImply) {
  const RadiosityProblem p = occluded_plates(8);
  for (int bits : {16, 8}) {
    const QuantisedScene q = quantise(p, {bits, 30});
    const int n = q.patch_count;
    const std::size_t dense_frame = protocol::kFrameOverhead + protocol::kColumnRunHeaderBytes + 2u * n;
    const std::size_t cobs_slack = protocol::cobs_max_encoded(dense_frame) - (dense_frame + 1);
    double implied = 0;
    std::uint64_t zeros = 0;
    for (int i = 0; i < n; ++i) {
      const FormFactorColumn c = q.column(static_cast<std::uint16_t>(i));
      std::int64_t column_zeros = 0, runs = 0;
      for (int j = 0; j < n; ++j) {
        if (c.mantissa[j] != 0) continue;
        ++column_zeros;
        if (j == 0 || c.mantissa[j - 1] != 0) ++runs;
      }
      zeros += static_cast<std::uint64_t>(column_zeros);
      implied += static_cast<double>(std::max<std::int64_t>(0, 2 * column_zeros - 2 * (runs + 1))) -
                 static_cast<double>(cobs_slack);
    }
    ASSERT_EQ(static_cast<double>(zeros), q.zero_fraction * n * n);
    // Long runs: their records cost less than half of what their zeros save, so this test has teeth.
    ASSERT_GT(implied, static_cast<double>(zeros)) << bits;
    const Upload dense = upload(q, ColumnEncoding::dense), runs = upload(q, ColumnEncoding::smallest);
    EXPECT_EQ(runs.frames, dense.frames) << bits;  // one run a column either way
    EXPECT_GE(static_cast<double>(dense.column_bytes) - static_cast<double>(runs.column_bytes), implied) << bits;
  }
}

}  // namespace
}  // namespace radbake
