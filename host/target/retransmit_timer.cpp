#include "target/retransmit_timer.h"

#include <algorithm>

namespace radbake {

RetransmitTimer::RetransmitTimer(Duration initial, Duration floor, Duration ceiling)
    : initial_(std::min(initial, ceiling)), floor_(std::min(floor, ceiling)), ceiling_(ceiling) {}

RetransmitTimer::Duration RetransmitTimer::wait(int timeouts) const {
  Duration base = measured_ ? std::clamp(srtt_ + 4 * rttvar_, floor_, ceiling_) : initial_;
  for (int k = 0; k < timeouts && base < ceiling_; ++k) base *= 2;  // bounded: doubles to the ceiling
  return std::min(base, ceiling_);
}

void RetransmitTimer::sample(Duration r) {
  if (!measured_) {
    srtt_ = r;
    rttvar_ = r / 2;
    measured_ = true;
    return;
  }
  const Duration error = srtt_ > r ? srtt_ - r : r - srtt_;
  rttvar_ = (3 * rttvar_ + error) / 4;  // β = 1/4
  srtt_ = (7 * srtt_ + r) / 8;          // α = 1/8
}

}  // namespace radbake
