// A scene of exactly the target's capacity, and one patch more, on the emulator board as a 16 KiB
// target (12 KiB of arena: streaming) and as a large one (240 KiB: resident).
//
// The capacity is the largest n with fw::session_arena_bytes(mode, n, channels) ≤ the arena the
// handshake reports. At n the scene solves, bit-identical to the core in-process and within
// testing::fixed_error_bound of the sphere's exact solution; at n + 1 the host refuses it before
// sending anything, naming both sizes, and the target itself refuses a BEGIN_SCENE of n + 1 with
// the capacity error carrying its arena size (a host that skipped the check gets no further).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

#include "fixed/fixed_solve.h"
#include "analytic/analytic_scenes.h"
#include "session/session.h"
#include "stability/solve_checks.h"
#include "support/fixed_error_bound.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"

namespace radbake::stability {
namespace {

using protocol::SolveMode;
constexpr std::uint8_t kChannels = 3;

std::uint16_t capacity(SolveMode mode, std::size_t arena_bytes) {
  std::uint16_t n = 0;
  while (n < 0xFFFF && fw::session_arena_bytes(mode, static_cast<std::uint16_t>(n + 1), kChannels) <= arena_bytes) ++n;
  return n;
}

// A sphere of n RGB patches with unequal areas and two emitters: every column dense (F_ji = A_i / A).
RadiosityProblem sphere(int n) {
  std::vector<double> area, rho, emission(static_cast<std::size_t>(n) * kChannels, 0.0);
  for (int i = 0; i < n; ++i) {
    area.push_back(1.0 + 0.25 * (i % 7));
    for (double r : {0.5, 0.6, 0.7}) rho.push_back(r);
  }
  for (int c = 0; c < kChannels; ++c)
    emission[static_cast<std::size_t>(c)] = 4.0, emission[static_cast<std::size_t>(n / 2 * kChannels + c)] = 1.0;
  return sphere_enclosure(area, kChannels, rho, emission);
}

RemoteSolveOptions options() {
  RemoteSolveOptions o;
  o.tolerance = 1e-4;
  o.max_shots = 1'000'000;
  return o;
}

std::vector<std::uint8_t> begin_scene(std::uint16_t n, SolveMode mode) {
  std::vector<std::uint8_t> payload(16);
  payload.resize(protocol::encode(protocol::BeginScene{n, kChannels, mode}, payload.data(), payload.size()));
  return payload;
}

void expect_refusal_names_both_sizes(const std::function<void()>& attempt, std::size_t needed, std::size_t arena) {
  try {
    attempt();
    ADD_FAILURE() << "a scene needing " << needed << " bytes was accepted by an arena of " << arena;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    std::printf("[stability] detail refused: %s\n", what.c_str());
    EXPECT_NE(what.find(std::to_string(needed)), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(arena)), std::string::npos) << what;
  }
}

// Solves the scene of exactly `capacity` patches on the board in `mode` and checks it.
void expect_capacity_scene_solves(const std::string& name, TargetLink& link, std::uint16_t n, SolveMode mode) {
  const RadiosityProblem p = sphere(n);
  const QuantisedScene q = quantise(p);
  RemoteScene remote(link, q, TargetMode::automatic);
  EXPECT_EQ(remote.mode(), mode) << name;
  const FixedSolveResult on_target = remote.solve(options());
  FixedSolveOptions local_options;
  local_options.tolerance = options().tolerance;
  local_options.max_shots = options().max_shots;
  local_options.record_shooters = true;
  local_options.lookahead = options().lookahead;
  const FixedSolveResult local = solve_fixed(q, local_options);
  EXPECT_EQ(on_target.radiosity_lsb, local.radiosity_lsb) << name;
  EXPECT_EQ(on_target.report.shots, local.report.shots) << name;
  EXPECT_EQ(on_target.report.stop, fw::StopReason::converged) << name;
  expect_sane(q, on_target, name);
  const std::vector<double> exact = sphere_enclosure_exact(p);
  const testing::ErrorBound bound = testing::fixed_error_bound(p, q, local, exact);
  worst_error_over_bound(on_target.radiosity, exact, bound.per_value);
  const double top = *std::max_element(exact.begin(), exact.end());
  print_figures({name, max_relative_error(on_target.radiosity, exact),
                 *std::max_element(bound.per_value.begin(), bound.per_value.end()) / top, &on_target, q.energy_error_fraction,
                 std::to_string(n) + " RGB patches, " + std::to_string(fw::session_arena_bytes(mode, n, kChannels)) + " of " +
                     std::to_string(link.target().arena_bytes) + " bytes"});
}

void expect_target_refuses(TargetLink& link, std::uint16_t n, SolveMode mode) {
  try {
    link.request(protocol::MessageType::begin_scene, begin_scene(n, mode));
    ADD_FAILURE() << "the target accepted " << n << " patches";
  } catch (const TargetError& e) {
    std::printf("[stability] detail the target refused: %s\n", e.what());
    EXPECT_EQ(e.reply().code, protocol::ErrorCode::capacity) << e.what();
    EXPECT_EQ(e.reply().value, link.target().arena_bytes) << e.what();
  }
}

TEST(TargetCapacity, SixteenKibStreamsExactlyItsCapacityAndRefusesOneMore) {
  EmulatorTransport emulator({"--profile", "16k"});
  TargetLink link(emulator);
  const std::size_t arena = link.handshake().arena_bytes;
  ASSERT_EQ(arena, 12u * 1024);
  const std::uint16_t n = capacity(SolveMode::streaming, arena);
  ASSERT_GT(fw::session_arena_bytes(SolveMode::resident, n, kChannels), arena);  // streaming is the only way
  expect_capacity_scene_solves("capacity 16k streaming", link, n, SolveMode::streaming);

  const QuantisedScene more = quantise(sphere(n + 1));
  const std::size_t needed = fw::session_arena_bytes(SolveMode::streaming, static_cast<std::uint16_t>(n + 1), kChannels);
  expect_refusal_names_both_sizes([&] { RemoteScene refused(link, more); }, needed, arena);
  expect_refusal_names_both_sizes([&] { solve_on_target(link, more, TargetMode::automatic, options()); }, needed, arena);
  expect_target_refuses(link, static_cast<std::uint16_t>(n + 1), SolveMode::streaming);
  std::printf("[stability] detail 16k: streaming capacity %u RGB patches (%zu of %zu bytes); %u need %zu\n", n,
              fw::session_arena_bytes(SolveMode::streaming, n, kChannels), arena, n + 1, needed);
}

TEST(TargetCapacity, LargeTargetHoldsExactlyItsResidentCapacityAndRefusesOneMoreResident) {
  EmulatorTransport emulator({"--profile", "264k"});
  TargetLink link(emulator);
  const std::size_t arena = link.handshake().arena_bytes;
  ASSERT_EQ(arena, 240u * 1024);
  const std::uint16_t n = capacity(SolveMode::resident, arena);
  expect_capacity_scene_solves("capacity 264k resident", link, n, SolveMode::resident);

  const QuantisedScene more = quantise(sphere(n + 1));
  const std::size_t needed = fw::session_arena_bytes(SolveMode::resident, static_cast<std::uint16_t>(n + 1), kChannels);
  expect_refusal_names_both_sizes([&] { RemoteScene refused(link, more, TargetMode::resident); }, needed, arena);
  expect_target_refuses(link, static_cast<std::uint16_t>(n + 1), SolveMode::resident);
  // Not refused when the host may choose: one patch over the resident capacity streams.
  RemoteScene streamed(link, more, TargetMode::automatic);
  EXPECT_EQ(streamed.mode(), SolveMode::streaming);
  std::printf("[stability] detail 264k: resident capacity %u RGB patches (%zu of %zu bytes); %u need %zu resident\n", n,
              fw::session_arena_bytes(SolveMode::resident, n, kChannels), arena, n + 1, needed);
}

}  // namespace
}  // namespace radbake::stability
