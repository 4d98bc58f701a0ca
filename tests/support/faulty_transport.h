// A transport that damages whole frames in both directions, as a bad cable, a full buffer or a
// confused adapter would: drops, corrupts (one bit), duplicates, delays (delivers after the next
// frame) and truncates them, each with its own probability, from a seeded generator so that a
// failing run can be replayed.
#pragma once

#include <deque>
#include <random>
#include <vector>

#include "transport/transport.h"

namespace radbake::testing {

struct FaultRates {
  double drop = 0, corrupt = 0, duplicate = 0, delay = 0, truncate = 0;
};

struct FaultCounts {
  int frames = 0, dropped = 0, corrupted = 0, duplicated = 0, delayed = 0, truncated = 0;
};

class FaultyTransport : public Transport {
 public:
  FaultyTransport(Transport& inner, FaultRates rates, std::uint32_t seed) : inner_(inner), rates_(rates), rng_(seed) {}
  std::string describe() const override { return inner_.describe() + " (with injected faults)"; }
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override;
  const FaultCounts& counts() const { return counts_; }

 private:
  struct Direction {
    std::vector<std::uint8_t> partial;  // bytes of a frame not yet delimited
    std::vector<std::uint8_t> held;     // a delayed frame, sent after the next one
    std::deque<std::uint8_t> ready;     // damaged output waiting to be delivered
  };
  void pass(Direction& d, std::span<const std::uint8_t> bytes);
  void damage(Direction& d, std::vector<std::uint8_t> frame);
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

  Transport& inner_;
  FaultRates rates_;
  std::mt19937 rng_;
  Direction to_target_, to_host_;
  FaultCounts counts_;
};

}  // namespace radbake::testing
