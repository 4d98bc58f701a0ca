// `radbake bench --sweep elements` (bench/element_sweep.h): normal, then every shooter size ×
// elements per side, each a bake of normal with --elements K at that patch size.
#include "bench/element_sweep.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

TEST(ElementSweep, IsNormalThenTheGridOfShooterSizeAndElementsPerSide) {
  ElementGrid grid;
  grid.per_scale = {6, 8};
  grid.per_side = {2, 3};
  const Sweep s = make_element_sweep(grid);
  ASSERT_EQ(s.points.size(), 5u);
  EXPECT_EQ(s.points[0].preset, "normal");
  EXPECT_EQ(s.reference.patches_per_scale, make_sweep(false).reference.patches_per_scale);
  const SweepPoint& p = s.points[4];
  EXPECT_EQ(p.name, "elements-3-extent-8");
  EXPECT_EQ(p.value, "3 x 3, scale/8");
  EXPECT_EQ(p.patches_per_scale, 8);
  EXPECT_EQ(p.bake_args, (std::vector<std::string>{"--quality", "normal", "--elements", "3"}));
  std::set<std::string> names;
  for (const SweepPoint& q : s.points) names.insert(q.name);
  EXPECT_EQ(names.size(), s.points.size());  // each point's folder is its own
}

TEST(ElementSweep, TheDefaultGridIsExtentFiveToNineByTwoToFour) {
  const Sweep s = make_element_sweep();
  EXPECT_EQ(s.points.size(), 1u + 5u * 3u);
  EXPECT_EQ(s.points.back().name, "elements-4-extent-9");
}

}  // namespace
}  // namespace radbake::bench
