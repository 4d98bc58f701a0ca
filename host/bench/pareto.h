// The Pareto front of a speed/accuracy sweep: the points no other point beats on both time and error.
// These are the only ones worth choosing a preset from; everything else costs more for less.
#pragma once

#include <span>
#include <vector>

namespace radbake::bench {

struct TradePoint {
  double seconds = 0;  // what the point costs
  double error = 0;    // what it gets wrong
};

// front[k] is true when no other point is at least as fast and at least as accurate and strictly
// better in one of the two. Equal points are all on the front (neither dominates the other).
std::vector<bool> pareto_front(std::span<const TradePoint> points);

}  // namespace radbake::bench
