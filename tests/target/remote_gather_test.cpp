// The final gather on the emulator board (target/remote_gather.h, protocol/gather.h): the
// elements' radiosities bit-identical to the firmware's gather run in-process, on every profile
// (whole rows packed to a frame, and rows larger than a frame in pieces), through 1 % of frames
// damaged; GATHERED's capacity exactly full and one over; GATHER refused before a solve.
#include "target/remote_gather.h"

#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "analytic/analytic_scenes.h"
#include "fixed/fixed_solve.h"
#include "radbake/protocol/gather.h"
#include "radbake/protocol/wire.h"
#include "support/faulty_transport.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"

namespace radbake {
namespace {

RemoteSolveOptions limits() {
  RemoteSolveOptions o;
  o.tolerance = 1e-3;
  return o;
}

// Random rows to the scene's patches: a third of the factors 0 (runs of them, as hidden pairs
// give), each row summing to at most 1, materials with ρ up to 0.999.
QuantisedRows random_rows(const QuantisedScene& q, std::uint32_t elements, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> rows, rho, emission;
  for (std::uint32_t e = 0; e < elements; ++e) {
    std::vector<double> row(q.patch_count);
    double sum = 0;
    for (std::size_t s = 0; s < row.size(); ++s) sum += (row[s] = (s / 8 + e) % 3 == 0 ? 0.0 : u(random));
    for (double& v : row) v *= u(random) / sum;
    rows.insert(rows.end(), row.begin(), row.end());
    for (int c = 0; c < q.channel_count; ++c) {
      rho.push_back(e % 5 == 0 ? 0.999 : u(random) * 0.9);
      emission.push_back(e % 11 == 0 ? 1.0 : 0.0);
    }
  }
  return quantise_rows({.element_count = elements,
                        .patch_count = q.patch_count,
                        .channel_count = q.channel_count,
                        .rows = rows,
                        .reflectance = rho,
                        .emission = emission,
                        .radiosity_scale = q.radiosity_scale});
}

TEST(RemoteGather, EveryProfileGathersBitIdenticallyToTheFirmwareInProcess) {
  // A row of 700 patches (1,400 bytes dense) fits a 4096-byte payload whole, a 1024-byte one only
  // as zero runs or in pieces; one of 500 goes in pieces through the 16k profile's 512.
  for (const auto& [n, channels, profile] :
       {std::tuple{100, 3, "264k"}, std::tuple{700, 3, "264k"}, std::tuple{700, 3, "64k"}, std::tuple{500, 1, "16k"}}) {
    const QuantisedScene q = quantise(asymmetric_scene(n, channels, 5));
    EmulatorTransport emulator({"--profile", profile});
    TargetLink link(emulator);
    link.handshake();
    const FixedSolveResult solved = solve_on_target(link, q, TargetMode::automatic, limits());
    const QuantisedRows rows = random_rows(q, 120, 9);
    const GatherResult expected = gather_fixed(rows, solved.radiosity_lsb);
    const std::uint64_t before = link.stats().requests;
    const GatherResult got = gather_on_target(link, rows);
    EXPECT_EQ(got.radiosity_lsb, expected.radiosity_lsb) << n << " on " << profile;
    EXPECT_EQ(got.saturations, expected.saturations);
    EXPECT_GT(link.stats().requests - before, 0u);
    if (n == 100 && std::string(profile) == "264k") {
      EXPECT_LT(link.stats().requests - before, 120u);  // rows packed
    }
  }
}

TEST(RemoteGather, OnePercentOfFramesDamagedChangesNoBit) {
  const QuantisedScene q = quantise(asymmetric_scene(300, 1, 3));
  EmulatorTransport emulator({"--profile", "16k"});
  testing::FaultyTransport faulty(emulator, {0.01, 0.01, 0.01, 0.01, 0.01}, 17);
  TargetLink link(faulty);
  link.handshake();
  const FixedSolveResult solved = solve_on_target(link, q, TargetMode::automatic, limits());
  const QuantisedRows rows = random_rows(q, 200, 4);
  EXPECT_EQ(gather_on_target(link, rows).radiosity_lsb, gather_fixed(rows, solved.radiosity_lsb).radiosity_lsb);
  EXPECT_GT(faulty.counts().dropped + faulty.counts().corrupted + faulty.counts().truncated, 0);
}

// A GATHER of `rows` one-factor rows of a one-patch grey scene.
std::vector<std::uint8_t> tiny_gather(std::uint16_t rows) {
  std::vector<std::uint8_t> p(protocol::kGatherHeaderBytes + rows * (protocol::gather_record_header_bytes(1) + 2));
  protocol::WireWriter w(p.data(), p.size());
  w.u32(0);
  w.u16(rows);
  w.u16(0);
  w.u16(1);
  for (std::uint16_t k = 0; k < rows; ++k) {
    w.u8(0);        // shift 0: the factor is the mantissa
    w.u16(0x8000);  // ρ ½
    w.u32(k);       // emission
    w.u16(2);
    w.u16(1);  // F = 1
  }
  return p;
}

TEST(RemoteGather, GatheredCapacityExactlyFullIsAnsweredAndOneOverRefused) {
  QuantisedScene q;
  q.patch_count = 1;
  q.channel_count = 1;
  q.area = {1};
  q.reflectance = {0x8000};
  q.emission = {1000};
  q.mantissa = {0};
  q.shift = {0};
  q.radiosity_scale = 1;
  EmulatorTransport emulator({"--profile", "264k"});
  TargetLink link(emulator);
  const protocol::HelloReply hello = link.handshake();
  // Before a solve: refused, naming the state.
  try {
    link.request(protocol::MessageType::gather, tiny_gather(1));
    ADD_FAILURE() << "GATHER before a solve was answered";
  } catch (const TargetError& e) {
    EXPECT_EQ(e.reply().code, protocol::ErrorCode::bad_state);
  }
  solve_on_target(link, q, TargetMode::automatic, limits());
  const std::uint16_t most = protocol::gathered_rows_per_payload(hello.max_payload, 1);
  ASSERT_EQ(most, (protocol::kGatheredPayloadMax - protocol::kGatheredHeaderBytes) / 4);
  const Answer full = link.request(protocol::MessageType::gather, tiny_gather(most));
  protocol::GatheredHeader h{};
  ASSERT_TRUE(protocol::decode(full.payload.data(), full.payload.size(), &h));
  EXPECT_EQ(h.rows, most);
  EXPECT_EQ(h.complete, 1);
  protocol::WireReader r(full.payload.data() + protocol::kGatheredHeaderBytes,
                         full.payload.size() - protocol::kGatheredHeaderBytes);
  for (std::uint16_t k = 0; k < most; ++k) EXPECT_EQ(r.u32(), k + 500u) << k;  // E_k + ½ · 1000
  try {
    link.request(protocol::MessageType::gather, tiny_gather(static_cast<std::uint16_t>(most + 1)));
    ADD_FAILURE() << "one row over GATHERED's capacity was answered";
  } catch (const TargetError& e) {
    EXPECT_EQ(e.reply().code, protocol::ErrorCode::out_of_range);
    EXPECT_EQ(e.reply().value, most);
  }
  // A factor above 1 is refused too.
  std::vector<std::uint8_t> above = tiny_gather(1);
  above.back() = 0;
  above[above.size() - 2] = 2;  // F = 2 at shift 0
  EXPECT_THROW(link.request(protocol::MessageType::gather, above), TargetError);
}

}  // namespace
}  // namespace radbake
