#include "bench/pareto.h"

namespace radbake::bench {

namespace {
bool dominates(const TradePoint& a, const TradePoint& b) {
  return a.seconds <= b.seconds && a.error <= b.error && (a.seconds < b.seconds || a.error < b.error);
}
}  // namespace

std::vector<bool> pareto_front(std::span<const TradePoint> points) {
  // Quadratic, and fine: a sweep has tens of points.
  std::vector<bool> front(points.size(), true);
  for (std::size_t k = 0; k < points.size(); ++k)
    for (std::size_t other = 0; other < points.size() && front[k]; ++other)
      if (other != k && dominates(points[other], points[k])) front[k] = false;
  return front;
}

}  // namespace radbake::bench
