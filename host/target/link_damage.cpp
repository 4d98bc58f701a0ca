#include "target/link_damage.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "radbake/protocol/frame.h"

namespace radbake {

void DamageEstimate::observe(std::size_t wire_bytes, bool damaged) {
  if (wire_bytes == 0) return;
  recent_.push_back({static_cast<std::uint32_t>(std::min<std::size_t>(wire_bytes, 0xFFFFFFFFu)), damaged});
  if (recent_.size() > kWindow) recent_.pop_front();
}

// The likelihood's derivative in p, times (1-p), is Σ_damaged S·q^S/(1-q^S) − Σ_whole S with
// q = 1-p; it falls as p rises, so its root is found by bisection (on log p: rates span decades).
double DamageEstimate::rate(bool* at_least) const {
  double whole_bytes = 0;
  std::uint32_t smallest_damaged = 0;
  for (const Frame& f : recent_) {
    if (!f.damaged) whole_bytes += f.bytes;
    else if (smallest_damaged == 0 || f.bytes < smallest_damaged) smallest_damaged = f.bytes;
  }
  if (at_least) *at_least = false;
  if (smallest_damaged == 0) return 0;
  if (whole_bytes == 0) {
    whole_bytes = smallest_damaged;
    if (at_least) *at_least = true;
  }
  std::map<std::uint32_t, int> damaged_by_size;  // frames at a run's budget share sizes: fewer powers to take
  for (const Frame& f : recent_)
    if (f.damaged) ++damaged_by_size[f.bytes];
  const auto slope = [&](double p) {
    double s = 0;
    for (const auto& [bytes, count] : damaged_by_size) {
      const double whole = std::pow(1 - p, bytes);
      s += count * (whole >= 1 ? 1 / p : bytes * whole / (1 - whole));  // S·q^S/(1−q^S) → 1/p as p → 0
    }
    return s - whole_bytes;
  };
  double lo = std::log(1e-9), hi = std::log(0.5);
  if (slope(std::exp(hi)) > 0) return 0.5;
  for (int k = 0; k < 32; ++k) {  // to a part in 10^8 of the rate
    const double mid = (lo + hi) / 2;
    (slope(std::exp(mid)) > 0 ? lo : hi) = mid;
  }
  return std::exp((lo + hi) / 2);
}

void FrameBudget::reset(std::uint16_t largest) {
  largest_ = largest;
  smallest_ = std::min(largest, kSmallest);
  payload_ = largest;
  clean_ = 0;
}

bool FrameBudget::shrink(double rate) {
  clean_ = 0;
  std::size_t next = payload_ / 2;
  if (rate > 0) {  // (1-p)^(S + overhead) = 1/2
    const double half = std::log(2.0) / -std::log1p(-rate) - static_cast<double>(protocol::frame_wire_bytes(0));
    if (half < static_cast<double>(next)) next = half > 0 ? static_cast<std::size_t>(half) : 0;
  }
  const auto shrunk = static_cast<std::uint16_t>(std::max<std::size_t>(next, smallest_));
  const bool smaller = shrunk < payload_;
  payload_ = std::min(payload_, shrunk);
  return smaller;
}

void FrameBudget::clean() {
  if (++clean_ < kCleanToGrow) return;
  clean_ = 0;
  payload_ = static_cast<std::uint16_t>(std::min<std::uint32_t>(largest_, 2u * payload_));
}

}  // namespace radbake
