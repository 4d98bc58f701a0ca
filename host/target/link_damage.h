// What the link's damage says: the likeliest rate at which it corrupts bytes, from the frames seen
// whole or damaged, and the payload size the host uses for its runs (PATCHES, COLUMN, RESULT)
// given that damage.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

namespace radbake {

// Bytes damaged independently at a rate p: a frame of S wire bytes arrives whole with probability
// (1-p)^S. The estimate is the maximum-likelihood p over the last kWindow frames.
class DamageEstimate {
 public:
  static constexpr std::size_t kWindow = 512;
  void observe(std::size_t wire_bytes, bool damaged);
  // 0 with no damage among the recent frames. When none of them arrived whole the likelihood has
  // no maximum below 1: the rate is then computed as if one more of the smallest had, and
  // *at_least (if given) is set: the true rate is higher.
  double rate(bool* at_least = nullptr) const;

 private:
  struct Frame {
    std::uint32_t bytes;
    bool damaged;
  };
  std::deque<Frame> recent_;
};

// The payload size for runs: the target's largest at first; after a request at that size that
// met damage, half of it, or less if the measured rate would let only half of such frames through
// whole; after kCleanToGrow clean requests at that size, twice it. Never below kSmallest (or the
// target's largest, if that is smaller) nor above the target's largest.
class FrameBudget {
 public:
  static constexpr std::uint16_t kSmallest = 64;  // holds one record of any run: 4 + 22 bytes of PATCHES, the largest
  static constexpr int kCleanToGrow = 8;
  // Sends in a row met by damage (refused, or answered damaged) before a request that may be built
  // smaller is: one damaged frame is chance; three in a row, at any rate worth shrinking for, is not.
  static constexpr int kDamagedBeforeShrink = 3;
  explicit FrameBudget(std::uint16_t largest = kSmallest) { reset(largest); }
  void reset(std::uint16_t largest);
  std::uint16_t payload() const { return payload_; }
  std::uint16_t smallest() const { return smallest_; }
  // Whether a request whose payloads were `bytes` (the larger of its own and its answer's) used this budget.
  bool at_budget(std::size_t bytes) const { return bytes * 2 > payload_; }
  // After damage at this size: true if the budget went down (false at the floor).
  bool shrink(double rate);
  void clean();

 private:
  std::uint16_t largest_ = kSmallest, smallest_ = kSmallest, payload_ = kSmallest;
  int clean_ = 0;
};

}  // namespace radbake
