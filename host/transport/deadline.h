// A relative timeout turned into a deadline, so a loop that waits several times (a partial
// write, skipped empty reports, a zero-length packet) never waits longer in total than asked.
#pragma once

#include <algorithm>
#include <chrono>
#include <climits>

namespace radbake {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Deadline(std::chrono::milliseconds timeout) : end_(Clock::now() + std::max(timeout, std::chrono::milliseconds(0))) {}

  // Time left, rounded up to whole milliseconds so a wait never ends just short of the deadline.
  std::chrono::milliseconds remaining() const {
    const auto left = end_ - Clock::now();
    if (left <= Clock::duration::zero()) return std::chrono::milliseconds(0);
    return std::chrono::ceil<std::chrono::milliseconds>(left);
  }
  bool expired() const { return Clock::now() >= end_; }

  // For poll() and hidapi: milliseconds as an int, never negative (negative means "forever").
  int remaining_ms() const { return static_cast<int>(std::min<long long>(remaining().count(), INT_MAX)); }
  // For libusb, where 0 means "forever": at least 1 ms.
  unsigned remaining_ms_at_least_one() const { return static_cast<unsigned>(std::max(remaining_ms(), 1)); }

 private:
  Clock::time_point end_;
};

}  // namespace radbake
