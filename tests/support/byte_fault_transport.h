// A transport that damages single bytes in both directions, as a noisy UART or a bad relay would:
// each byte, independently, is flipped (one bit), dropped or duplicated with its own probability,
// from a seeded generator so that a failing run can be replayed. Unlike FaultyTransport (whole
// frames), a fault here can hit a delimiter: frames merge, split or shorten as on a real wire.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "transport/transport.h"

namespace radbake::testing {

// Per byte, each way.
struct ByteFaultRates {
  double flip = 0, drop = 0, duplicate = 0;
};

// `rate` of the bytes damaged, split evenly between the three faults.
inline ByteFaultRates each_fault(double rate) { return {rate / 3, rate / 3, rate / 3}; }

struct ByteFaultCounts {
  std::uint64_t bytes = 0, flipped = 0, dropped = 0, duplicated = 0;
  std::uint64_t damaged() const { return flipped + dropped + duplicated; }
};

class ByteFaultTransport : public Transport {
 public:
  ByteFaultTransport(Transport& inner, ByteFaultRates rates, std::uint32_t seed) : inner_(inner), rates_(rates), rng_(seed) {}
  std::string describe() const override { return inner_.describe() + " (with byte faults)"; }
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override;
  void set_rates(ByteFaultRates rates) { rates_ = rates; }  // from the next byte on, as a link that gets worse or better
  const ByteFaultCounts& to_target() const { return to_target_; }
  const ByteFaultCounts& to_host() const { return to_host_; }

 private:
  void damage(std::span<const std::uint8_t> in, ByteFaultCounts& counts, std::vector<std::uint8_t>& out);

  Transport& inner_;
  ByteFaultRates rates_;
  std::mt19937 rng_;
  ByteFaultCounts to_target_, to_host_;
  std::deque<std::uint8_t> ready_;  // damaged bytes for the host not yet read (a duplicate can overflow a read)
};

}  // namespace radbake::testing
