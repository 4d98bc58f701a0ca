// What the link learns from what it measures: the retransmission timeout from round trips, the
// corruption rate from frames seen whole or damaged, the payload budget from both.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "radbake/protocol/frame.h"
#include "target/link_damage.h"
#include "target/retransmit_timer.h"

namespace radbake {
namespace {

using us = std::chrono::microseconds;
using ms = std::chrono::milliseconds;

TEST(RetransmitTimer, WaitsTheInitialTimeoutUntilARoundTripIsMeasured) {
  const RetransmitTimer timer(ms(500), ms(20), ms(2000));
  EXPECT_FALSE(timer.measured());
  EXPECT_EQ(timer.wait(0), ms(500));
  EXPECT_EQ(timer.wait(1), ms(1000));  // doubled after a timeout
  EXPECT_EQ(timer.wait(5), ms(2000));  // to the ceiling, no further
}

TEST(RetransmitTimer, FollowsJacobsonKarelsSmoothedRoundTripPlusFourVariations) {
  RetransmitTimer timer(ms(500), ms(1), ms(2000));
  timer.sample(ms(10));  // the first: SRTT = R, RTTVAR = R/2
  EXPECT_EQ(timer.smoothed(), ms(10));
  EXPECT_EQ(timer.variation(), ms(5));
  EXPECT_EQ(timer.wait(0), ms(30));
  timer.sample(ms(10));  // RTTVAR = 3/4·5 + 1/4·0, SRTT = 7/8·10 + 1/8·10
  EXPECT_EQ(timer.variation(), us(3750));
  EXPECT_EQ(timer.wait(0), us(25000));
  timer.sample(ms(18));  // RTTVAR = 3/4·3.75 + 1/4·8, SRTT = 7/8·10 + 1/8·18
  EXPECT_EQ(timer.variation(), us(4812));
  EXPECT_EQ(timer.smoothed(), ms(11));
  EXPECT_EQ(timer.wait(0), us(11000 + 4 * 4812));
  EXPECT_EQ(timer.wait(2), us(4 * (11000 + 4 * 4812)));
}

TEST(RetransmitTimer, KeepsBetweenItsFloorAndCeiling) {
  RetransmitTimer fast(ms(500), ms(20), ms(500));
  fast.sample(us(100));  // a pipe's round trip: 300 µs computed, the floor wins
  EXPECT_EQ(fast.wait(0), ms(20));
  RetransmitTimer slow(ms(500), ms(20), ms(500));
  slow.sample(ms(400));  // 400 + 4·200 ms computed, the ceiling wins
  EXPECT_EQ(slow.wait(0), ms(500));
  const RetransmitTimer upside_down(ms(1), ms(20), ms(1));  // a floor above the ceiling is lowered to it
  EXPECT_EQ(upside_down.wait(0), ms(1));
  EXPECT_EQ(upside_down.wait(3), ms(1));
}

// Frames of 0.1/rate to 1/rate bytes (about 10 % to 63 % of them damaged: some 200 of the 512
// in the window, so the estimate is good to about 7 %), each byte damaged at `rate`.
DamageEstimate frames_at(double rate, std::uint32_t seed, int frames = 512) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> size(static_cast<int>(0.1 / rate), static_cast<int>(1 / rate));
  std::bernoulli_distribution bad(rate);
  DamageEstimate e;
  for (int f = 0; f < frames; ++f) {
    const int bytes = size(rng);
    bool damaged = false;
    for (int b = 0; b < bytes; ++b) damaged = bad(rng) || damaged;
    e.observe(static_cast<std::size_t>(bytes), damaged);
  }
  return e;
}

TEST(DamageEstimate, FindsTheRateItsFramesWereDamagedAt) {
  EXPECT_EQ(DamageEstimate{}.rate(), 0);
  DamageEstimate clean;
  for (int f = 0; f < 100; ++f) clean.observe(500, false);
  EXPECT_EQ(clean.rate(), 0);
  for (const double rate : {1e-4, 1e-3, 3e-3}) {
    bool at_least = true;
    const double found = frames_at(rate, 7).rate(&at_least);
    EXPECT_FALSE(at_least);
    EXPECT_NEAR(found, rate, 0.2 * rate) << rate;
  }
}

TEST(DamageEstimate, WhenNoFrameArrivedWholeTheRateIsALowerBound) {
  DamageEstimate e;
  for (int f = 0; f < 8; ++f) e.observe(4110, true);
  bool at_least = false;
  const double rate = e.rate(&at_least);
  EXPECT_TRUE(at_least);
  // As if one in nine had arrived whole: (1-p)^4110 = 1/9.
  EXPECT_NEAR(rate, -std::log1p(-(1 - std::pow(1.0 / 9, 1.0 / 4110))), 0.05 * rate);
  EXPECT_GT(rate, 5e-4);
}

TEST(DamageEstimate, ForgetsAllButTheRecentFrames) {
  DamageEstimate e;
  for (int f = 0; f < 100; ++f) e.observe(500, true);
  for (std::size_t f = 0; f < DamageEstimate::kWindow; ++f) e.observe(500, false);
  EXPECT_EQ(e.rate(), 0);  // the link got better: the old damage no longer counts
}

TEST(FrameBudget, ShrinksOnDamageAndGrowsBackAfterCleanRunsWithinItsBounds) {
  FrameBudget b(4096);
  EXPECT_EQ(b.payload(), 4096);
  EXPECT_TRUE(b.shrink(0));  // no rate measured: halved
  EXPECT_EQ(b.payload(), 2048);
  EXPECT_TRUE(b.shrink(1e-3));  // half of 2048 lets 36 % through whole at 10^-3; ln 2 / 10^-3 − overhead does 50 %
  EXPECT_EQ(b.payload(), static_cast<std::uint16_t>(std::log(2.0) / -std::log1p(-1e-3) - protocol::frame_wire_bytes(0)));
  EXPECT_TRUE(b.shrink(0.05));  // far too noisy for anything: the floor
  EXPECT_EQ(b.payload(), FrameBudget::kSmallest);
  EXPECT_FALSE(b.shrink(0.05));
  EXPECT_EQ(b.payload(), FrameBudget::kSmallest);
  for (int k = 0; k < FrameBudget::kCleanToGrow - 1; ++k) b.clean();
  EXPECT_EQ(b.payload(), FrameBudget::kSmallest);
  b.clean();
  EXPECT_EQ(b.payload(), 2 * FrameBudget::kSmallest);
  b.shrink(0);  // damage resets the count of clean requests
  for (int k = 0; k < FrameBudget::kCleanToGrow - 1; ++k) b.clean();
  EXPECT_EQ(b.payload(), FrameBudget::kSmallest);
  for (int k = 0; k < 100 * FrameBudget::kCleanToGrow; ++k) b.clean();
  EXPECT_EQ(b.payload(), 4096);  // never above the target's largest
  EXPECT_TRUE(b.at_budget(2049));
  EXPECT_FALSE(b.at_budget(2048));
}

TEST(FrameBudget, ATargetWithPayloadsBelowTheFloorKeepsItsOwn) {
  FrameBudget b(40);
  EXPECT_EQ(b.payload(), 40);
  EXPECT_FALSE(b.shrink(0.5));
  EXPECT_EQ(b.payload(), 40);
}

}  // namespace
}  // namespace radbake
