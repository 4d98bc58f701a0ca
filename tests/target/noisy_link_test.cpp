// The link through byte-level damage (tests/support/byte_fault_transport.h): flips, drops and
// duplicates at a per-byte rate each way, so that delimiters are hit too and frames merge, split
// and shorten. Up to 1 % per byte a solve completes bit-identical to the one in-process; at 5 %
// the link refuses, naming damage and the rate it measured; silence is still called silence.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <thread>

#include "fixed/fixed_solve.h"
#include "radbake/protocol/frame.h"
#include "analytic/analytic_scenes.h"
#include "support/identical_solves.h"
#include "support/byte_fault_transport.h"
#include "support/remote_solve_fixture.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"

namespace radbake {
namespace {

using testing::ByteFaultTransport;
using testing::each_fault;

QuantisedScene scene(int n, int channels = 3) { return quantise(asymmetric_scene(n, channels, 11)); }
RemoteSolveOptions options() { return test_support::link_test_limits(); }
FixedSolveResult in_process(const QuantisedScene& q) { return test_support::solve_in_process(q); }

struct Case {
  const char* profile;  // 264k: 4096-byte payloads, resident; 16k: 512-byte payloads
  TargetMode mode;
};
constexpr Case kCases[] = {{"264k", TargetMode::resident}, {"16k", TargetMode::streaming}};

TEST(NoisyLink, ByteFaultsUpToOnePercentEachWayGiveTheBitIdenticalSolve) {
  const QuantisedScene q = scene(60);
  const FixedSolveResult local = in_process(q);
  for (const double rate : {1e-4, 1e-3, 1e-2}) {
    for (const Case& c : kCases) {
      EmulatorTransport emulator({"--profile", c.profile});
      ByteFaultTransport noisy(emulator, each_fault(rate), 2026);
      TargetLink link(noisy);
      const std::uint16_t largest = link.handshake().max_payload;
      test_support::expect_identical_solves(solve_on_target(link, q, c.mode, options()), local);
      const std::string what = std::string(c.profile) + " at " + std::to_string(rate);
      // The faults were there each way, in about the numbers asked for, and were got through (at
      // 10^-4 the short answers of a resident upload may see none).
      EXPECT_GT(noisy.to_target().damaged(), 0u) << what;
      if (rate >= 1e-3) {
        EXPECT_GT(noisy.to_host().damaged(), 0u) << what;
      }
      for (const testing::ByteFaultCounts& way : {noisy.to_target(), noisy.to_host()}) {
        EXPECT_NEAR(static_cast<double>(way.damaged()), rate * static_cast<double>(way.bytes),
                    5 * std::sqrt(rate * static_cast<double>(way.bytes)) + 1)
            << what;
      }
      if (rate >= 1e-2) {
        // Damage that persists shrinks the frames; the measured rate is the one injected, within 2×.
        EXPECT_GT(link.stats().payload_shrinks, 0u) << what;
        EXPECT_LT(link.stats().smallest_payload, largest) << what;
        EXPECT_GT(link.damage_rate(), rate / 2) << what;
        EXPECT_LT(link.damage_rate(), rate * 2) << what;
      }
    }
  }
}

// The limit: at 5 % per byte even the smallest frames (64-byte payloads, about 80 bytes on the
// wire) arrive whole 2 % of the time or less, each way, and some request runs out of sends.
TEST(NoisyLink, AtFivePercentTheLinkRefusesNamingDamageAndTheRate) {
  const QuantisedScene q = scene(60);
  for (const Case& c : kCases) {
    EmulatorTransport emulator({"--profile", c.profile});
    ByteFaultTransport noisy(emulator, each_fault(0.05), 2026);
    TargetLink link(noisy);
    try {
      link.handshake();
      solve_on_target(link, q, c.mode, options());
      FAIL() << c.profile << ": a solve at 5 % per byte completed";
    } catch (const LinkError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("all refused or damaged"), std::string::npos) << what;
      EXPECT_EQ(what.find("did not answer"), std::string::npos) << what;
      const std::size_t about = what.find("corrupts about ");
      ASSERT_NE(about, std::string::npos) << what;
      const double per_ten_thousand = std::stod(what.substr(about + 15));
      EXPECT_GT(per_ten_thousand, 250) << what;  // 500 injected
      EXPECT_LT(per_ten_thousand, 1000) << what;
      EXPECT_NE(what.find("in 10^4 bytes"), std::string::npos) << what;
    }
  }
}

// Answers HELLO (so that a round trip is measured), then nothing: a target that hangs.
class HangsAfterHello : public Transport {
 public:
  std::string describe() const override { return "hung"; }
  void write(std::span<const std::uint8_t> bytes) override {
    for (std::uint8_t b : bytes) {
      if (decoder_.feed(b) != protocol::DecodeStatus::frame) continue;
      if (answered_++ > 0) continue;
      protocol::HelloReply h{};
      h.protocol_version = protocol::kProtocolVersion;
      h.max_payload = 256;
      h.session = 9;
      std::uint8_t payload[64];
      frame(protocol::MessageType::hello_reply, 0, decoder_.frame().header.sequence, payload,
            protocol::encode(h, payload, sizeof payload));
    }
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    if (out_.empty()) std::this_thread::sleep_for(timeout);  // as a real link waits for its first byte
    std::size_t n = 0;
    while (n < out.size() && !out_.empty()) out[n++] = out_.front(), out_.pop_front();
    return n;
  }
  int answered_ = 0;

 protected:
  void frame(protocol::MessageType type, std::uint8_t flags, std::uint16_t sequence, const std::uint8_t* payload,
             std::size_t length) {
    const protocol::FrameHeader h{static_cast<std::uint8_t>(type), flags, sequence, 9, static_cast<std::uint16_t>(length)};
    std::vector<std::uint8_t> scratch(length + protocol::kFrameOverhead), wire(protocol::frame_wire_bytes(length));
    wire.resize(protocol::encode_frame(h, payload, scratch.data(), scratch.size(), wire.data(), wire.size()));
    out_.insert(out_.end(), wire.begin(), wire.end());
  }
  std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(protocol::frame_wire_bytes(4096));
  protocol::FrameDecoder decoder_{buffer_.data(), buffer_.size()};
  std::deque<std::uint8_t> out_;
};

TEST(NoisyLink, ATargetThatStopsAnsweringIsStillCalledSilentAfterBackingOff) {
  HangsAfterHello target;
  TargetLink link(target, {std::chrono::milliseconds(200), 5});
  link.handshake();
  try {
    link.request(protocol::MessageType::status, {});
    FAIL() << "silence was taken for an answer";
  } catch (const LinkError& e) {
    // The measured round trip is far below the 50 ms floor: waits of 50, 100, 200, 200, 200 ms.
    EXPECT_EQ(std::string(e.what()),
              "hung did not answer STATUS after 5 attempts, waiting 50 to 200 ms, nothing came back: "
              "is the target running and on this link?");
  }
  EXPECT_EQ(link.stats().timeouts, 5u);
  EXPECT_EQ(link.stats().retransmits, 4u);
}

TEST(NoisyLink, ATargetThatNeverAnswersIsCalledSilentNotDamaged) {
  HangsAfterHello target;
  target.answered_ = 1;  // not even HELLO
  TargetLink link(target, {std::chrono::milliseconds(20), 8});
  try {
    link.handshake();
    FAIL() << "silence was taken for an answer";
  } catch (const LinkError& e) {
    // No round trip measured: the first wait, which is also the ceiling, every time.
    EXPECT_EQ(
        std::string(e.what()),
        "hung did not answer HELLO after 8 attempts, 20 ms each, nothing came back: is the target running and on this link?");
  }
  EXPECT_EQ(target.answered_, 9);  // 1 + the 8 sends it saw
}

// Refuses every frame as a target does one whose CRC does not match.
class RefusesEverything : public HangsAfterHello {
 public:
  void write(std::span<const std::uint8_t> bytes) override {
    for (std::uint8_t b : bytes) {
      if (decoder_.feed(b) != protocol::DecodeStatus::frame) continue;
      ++answered_;
      const protocol::ErrorReply e{protocol::ErrorCode::bad_crc, 0, 0};
      std::uint8_t payload[16];
      frame(protocol::MessageType::error, protocol::kFlagUnsequenced, 0, payload, protocol::encode(e, payload, sizeof payload));
    }
  }
};

TEST(NoisyLink, ATargetThatRefusesEveryFrameIsCalledDamagedNotSilent) {
  RefusesEverything target;
  TargetLink link(target, {std::chrono::milliseconds(200), 8, 12});
  try {
    link.handshake();
    FAIL() << "refusals were taken for an answer";
  } catch (const LinkError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find("hung: no good answer to HELLO in 12 sends: 12 answers, all refused or damaged (12 refused by the target: "
                  "12 bad CRC); the link corrupts "),
        std::string::npos)
        << what;
  }
  EXPECT_EQ(target.answered_, 12);
  EXPECT_EQ(link.stats().refusals, 12u);
  EXPECT_EQ(link.stats().timeouts, 0u);  // each refusal brought the resend at once
}

// Flips one bit of the first answer the target sends: the host must resend at once, not wait.
class DamagesFirstAnswer : public Transport {
 public:
  explicit DamagesFirstAnswer(Transport& inner) : inner_(inner) {}
  std::string describe() const override { return inner_.describe(); }
  void write(std::span<const std::uint8_t> bytes) override { inner_.write(bytes); }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    const std::size_t n = inner_.read(out, timeout);
    if (n > 2 && !damaged_) {
      out[1] = out[1] == 0x01 ? 0x03 : 0x01;  // never a delimiter
      damaged_ = true;
    }
    return n;
  }

 private:
  Transport& inner_;
  bool damaged_ = false;
};

TEST(NoisyLink, ADamagedAnswerBringsAResendAtOnceNotATimeout) {
  EmulatorTransport emulator({"--profile", "16k"});
  DamagesFirstAnswer damaging(emulator);
  TargetLink link(damaging, {std::chrono::milliseconds(60000), 8});  // a timeout would hang the test for a minute
  EXPECT_STREQ(link.handshake().target_name, "emulator");
  EXPECT_EQ(link.stats().corrupt_received, 1u);
  EXPECT_EQ(link.stats().retransmits, 1u);
  EXPECT_EQ(link.stats().timeouts, 0u);
}

// Damages the answers to the host's sends number `from` to `from + count - 1` (counted from 1):
// the target acts on the first of them, the host never sees it said so.
class DamagesAnswersTo : public Transport {
 public:
  DamagesAnswersTo(Transport& inner, std::vector<std::pair<int, int>> spans) : inner_(inner), spans_(std::move(spans)) {}
  // (spans: {from, count} pairs)
  std::string describe() const override { return inner_.describe(); }
  void write(std::span<const std::uint8_t> bytes) override {
    ++sends_;
    damage_next_ = false;
    for (const auto& [from, count] : spans_) damage_next_ = damage_next_ || (sends_ >= from && sends_ < from + count);
    inner_.write(bytes);
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    const std::size_t n = inner_.read(out, timeout);
    if (damage_next_ && n > 2) {
      out[1] = out[1] == 0x01 ? 0x03 : 0x01;  // never a delimiter
      damage_next_ = false;
      ++damaged;
    }
    return n;
  }
  int damaged = 0;

 private:
  Transport& inner_;
  std::vector<std::pair<int, int>> spans_;
  int sends_ = 0;
  bool damage_next_ = false;
};

// A run given up on for a smaller one had reached the target: the smaller one is refused as out of
// order, and the host takes the target's count as the run's delivery rather than failing.
TEST(NoisyLink, ARunThatArrivedThoughItsAnswersWereLostIsTakenAsDelivered) {
  const QuantisedScene q = scene(300);  // PATCHES in two runs at 4096 bytes (186 and 114 patches); columns of 607
  // Sends: 1 HELLO, 2 BEGIN_SCENE, 3 and 4 PATCHES, 5 the first COLUMN. Each third damaged answer
  // in a row shrinks the budget (to what the measured damage lets through half the time).
  struct Lost {
    int from, count;  // the sends whose answers are damaged
    std::uint64_t shrinks;
  };
  // PATCHES from 186: one shrink takes the budget below its 2,512 bytes; rebuilt, it is refused
  // (the target holds all 300) and taken as delivered. COLUMN 0: the third shrink takes the budget
  // below its 607 bytes; rebuilt, it is refused (the target holds the whole column) and taken.
  for (const Lost& c : {Lost{4, 3, 1}, Lost{5, 9, 3}}) {
    EmulatorTransport emulator({"--profile", "264k"});
    DamagesAnswersTo damaging(emulator, {{c.from, c.count}});
    TargetLink link(damaging);
    link.handshake();
    RemoteScene remote(link, q, TargetMode::resident);
    EXPECT_EQ(damaging.damaged, c.count);
    EXPECT_EQ(link.stats().payload_shrinks, c.shrinks) << c.from;
    EXPECT_EQ(link.stats().refusals, 0u) << c.from;  // the target read every frame
    test_support::expect_identical_solves(remote.solve(options()), in_process(q));
  }
}

TEST(NoisyLink, PayloadsShrinkWhileDamagePersistsAndGrowBackAfterCleanRuns) {
  const QuantisedScene q = scene(150);  // PATCHES: 3,300 bytes; resident columns of 300
  EmulatorTransport emulator({"--profile", "264k"});
  ByteFaultTransport noisy(emulator, each_fault(1e-2), 7);
  TargetLink link(noisy);
  const std::uint16_t largest = link.handshake().max_payload;
  RemoteScene remote(link, q, TargetMode::resident);
  const std::uint16_t damaged = link.payload_budget();
  EXPECT_LT(damaged, 512);  // 1 % per byte: a 4 KiB frame arrives whole once in 10^18
  noisy.set_rates({});
  int updates = 0;
  while (link.payload_budget() < largest && updates < 20) {
    remote.update_materials(q);  // PATCHES only, run after run at the budget
    ++updates;
  }
  EXPECT_EQ(link.payload_budget(), largest) << updates << " clean uploads of the materials";
  test_support::expect_identical_solves(remote.solve(options()), in_process(q));
}

}  // namespace
}  // namespace radbake
