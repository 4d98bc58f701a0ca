#include "support/byte_fault_transport.h"

namespace radbake::testing {

void ByteFaultTransport::damage(std::span<const std::uint8_t> in, ByteFaultCounts& counts, std::vector<std::uint8_t>& out) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double flip = rates_.flip, drop = flip + rates_.drop, duplicate = drop + rates_.duplicate;
  for (const std::uint8_t b : in) {
    ++counts.bytes;
    const double u = unit(rng_);  // one draw a byte: at most one fault each
    if (u < flip) {
      ++counts.flipped;
      out.push_back(static_cast<std::uint8_t>(b ^ (1u << std::uniform_int_distribution<int>(0, 7)(rng_))));
    } else if (u < drop) {
      ++counts.dropped;
    } else if (u < duplicate) {
      ++counts.duplicated;
      out.push_back(b);
      out.push_back(b);
    } else {
      out.push_back(b);
    }
  }
}

void ByteFaultTransport::write(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> out;
  out.reserve(bytes.size() + 16);
  damage(bytes, to_target_, out);
  if (!out.empty()) inner_.write(out);
}

std::size_t ByteFaultTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (ready_.empty()) {
    std::vector<std::uint8_t> in(out.size());
    in.resize(inner_.read(in, timeout));
    std::vector<std::uint8_t> damaged;
    damage(in, to_host_, damaged);
    ready_.insert(ready_.end(), damaged.begin(), damaged.end());
  }
  std::size_t n = 0;
  while (n < out.size() && !ready_.empty()) {
    out[n++] = ready_.front();
    ready_.pop_front();
  }
  return n;
}

}  // namespace radbake::testing
