// The conservative blocker test: nothing in an empty room (its walls are left out of the index
// altogether), a block between two patches found, a block beside them or touching them not.
#include "formfactor/high/blocker_index.h"

#include <gtest/gtest.h>

#include "ff_test_scenes.h"
#include "formfactor/exact/prepared_polygon.h"

namespace radbake::formfactor::high {
namespace {

bool may_block(const BlockerIndex& index, const FormFactorScene& s, int i, int j) {
  const exact::PreparedPolygon pi(s.patches[static_cast<std::size_t>(i)].vertices);
  const exact::PreparedPolygon pj(s.patches[static_cast<std::size_t>(j)].vertices);
  return index.may_block(pi.vertices(), pi.plane(), i, pj.vertices(), pj.plane(), j);
}

TEST(BlockerIndex, AClosedRoomHoldsNothingAndNoPairNeedsRays) {
  const FormFactorScene s = testing::closed_cube(3);
  const BlockerIndex index(s, 1e-9);
  EXPECT_EQ(index.group_count(), 0u);  // every wall has the whole room on one side
  for (int i = 0; i < static_cast<int>(s.patches.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(s.patches.size()); ++j) ASSERT_FALSE(may_block(index, s, i, j));
}

TEST(BlockerIndex, ABlockIsFoundBetweenAPairAndNotBesideIt) {
  // The unit cube cut 4 × 4, a block over floor cells x, y in [0.25, 0.5] of height 0.5.
  FormFactorScene s = testing::closed_cube(4);
  testing::add_box_on_floor(s, 0.25, 0.5, 0.25, 0.5, 0.5, 1);
  const BlockerIndex index(s, 1e-9);
  EXPECT_EQ(index.group_count(), 5u);  // the block's five faces; the room's walls support it
  // Floor cell (0, 1) (x 0 … 0.25, y 0.25 … 0.5) and wall x = 1 cell (z 0 … 0.25, y 0.25 … 0.5),
  // the block in between: patch 16·3 + 4·1 + 0 of face x = 1 (u along y, v along z).
  const int floor_left = 1 * 4 + 0, wall_right = 3 * 16 + 1 * 4 + 0;
  EXPECT_TRUE(may_block(index, s, floor_left, wall_right));
  // Floor cell (3, 3) and the ceiling cell above it: nowhere near the block.
  EXPECT_FALSE(may_block(index, s, 3 * 4 + 3, 16 + 3 * 4 + 3));
  // A block patch with the ceiling: its own faces do not count, the others do not reach between.
  const int top = 6 * 16;
  EXPECT_FALSE(may_block(index, s, top, 16 + 1 * 4 + 1));
}

TEST(BlockerIndex, AnOccluderTouchingThePairOnlyAlongItsPlaneDoesNotCount) {
  // Parallel squares at gap 1; an occluder in the plane of patch 0, beside it and sharing its edge,
  // and one in the plane of patch 1 (on the pair's boundary, in no segment's way).
  FormFactorScene s = testing::parallel_squares(1.0);
  s.occluders.push_back(testing::square_occluder(1.0, 0.0, 1.0, 0.0));
  s.occluders.push_back(testing::square_occluder(-1.0, 0.0, 1.0, 1.0));
  EXPECT_FALSE(may_block(BlockerIndex(s, 1e-9), s, 0, 1));
  s.occluders.push_back(testing::square_occluder(0.9, 0.9, 0.5, 0.5));  // a corner reaching in
  EXPECT_TRUE(may_block(BlockerIndex(s, 1e-9), s, 0, 1));
}

}  // namespace
}  // namespace radbake::formfactor::high
