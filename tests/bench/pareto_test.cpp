#include "bench/pareto.h"

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

TEST(ParetoFront, KeepsOnlyPointsNothingBeatsOnBoth) {
  // (seconds, error): b is beaten by a (faster and more accurate); d by c; e only on time by a.
  const std::vector<TradePoint> points{{1, 0.10}, {2, 0.20}, {3, 0.01}, {4, 0.05}, {0.5, 0.50}};
  EXPECT_EQ(pareto_front(points), (std::vector<bool>{true, false, true, false, true}));
}

TEST(ParetoFront, EqualPointsAreBothOnItAndATieOnOneAxisIsBeaten) {
  const std::vector<TradePoint> points{{1, 0.1}, {1, 0.1}, {1, 0.2}, {2, 0.1}};
  EXPECT_EQ(pareto_front(points), (std::vector<bool>{true, true, false, false}));
}

TEST(ParetoFront, OnePointAndNoneAreTrivial) {
  EXPECT_EQ(pareto_front(std::vector<TradePoint>{{3, 3}}), std::vector<bool>{true});
  EXPECT_TRUE(pareto_front({}).empty());
}

}  // namespace
}  // namespace radbake::bench
