// How long the host waits for an answer before it sends again: Jacobson/Karels (RFC 6298) from
// the round trips it measures, SRTT + 4·RTTVAR kept between a floor and a ceiling, doubled after
// each timeout of one request. Sends after a timeout of the same request are not measured (Karn):
// what comes back could answer either. Until the first measurement it waits `initial`.
#pragma once

#include <chrono>

namespace radbake {

class RetransmitTimer {
 public:
  using Duration = std::chrono::microseconds;
  // A floor above the ceiling is lowered to it.
  RetransmitTimer(Duration initial, Duration floor, Duration ceiling);
  // The wait after a send of a request that has already timed out `timeouts` times.
  Duration wait(int timeouts) const;
  void sample(Duration round_trip);
  bool measured() const { return measured_; }
  Duration smoothed() const { return srtt_; }
  Duration variation() const { return rttvar_; }

 private:
  Duration initial_, floor_, ceiling_;
  bool measured_ = false;
  Duration srtt_{0}, rttvar_{0};
};

}  // namespace radbake
