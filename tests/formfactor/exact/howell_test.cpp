// The oracles themselves, against DESIGN.md's numbers and against each other: the offset corner
// sums must reduce to the catalogue's special cases, add up over pieces and be reciprocal.
#include "formfactor/exact/howell.h"

#include <gtest/gtest.h>

namespace radbake::formfactor::exact::howell {
namespace {

TEST(Howell, ParallelOpposedUnitSquaresMatchTheCatalogue) {
  EXPECT_NEAR(parallel_opposed_rectangles(1, 1, 1.0), 0.199824896, 1e-9);
  EXPECT_NEAR(parallel_opposed_rectangles(1, 1, 0.5), 0.415253284, 1e-9);
  EXPECT_NEAR(parallel_opposed_rectangles(1, 1, 2.0), 0.068589589, 1e-9);
  EXPECT_NEAR(parallel_opposed_rectangles(1, 1, 10.0), 0.003162057, 1e-9);
}

TEST(Howell, PerpendicularRectanglesSharingAnEdgeMatchTheCatalogue) {
  EXPECT_NEAR(perpendicular_rectangles_shared_edge(1, 1, 1), 0.200043776, 1e-9);
  EXPECT_NEAR(perpendicular_rectangles_shared_edge(1, 1, 2), 0.232852603, 1e-9);
  EXPECT_NEAR(perpendicular_rectangles_shared_edge(1, 2, 1), 0.116426301, 1e-9);
}

TEST(Howell, CoaxialDisksMatchTheCatalogue) {
  EXPECT_NEAR(coaxial_disks(1, 1, 1), 0.381966011, 1e-9);
  EXPECT_NEAR(coaxial_disks(1, 1, 3), 0.091673087, 1e-9);
  // Reciprocity between unequal disks: r1² F_12 = r2² F_21.
  EXPECT_NEAR(1.0 * coaxial_disks(1, 2, 1.5), 4.0 * coaxial_disks(2, 1, 1.5), 1e-15);
}

TEST(Howell, ElementToCoaxialDiskIsRSquaredOverRSquaredPlusHSquared) {
  EXPECT_DOUBLE_EQ(element_to_coaxial_disk(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(element_to_coaxial_disk(3, 4), 9.0 / 25.0);
}

TEST(Howell, ElementUnderACornerTendsToAQuarterOfTheHemisphere) {
  EXPECT_NEAR(element_to_parallel_rectangle_corner(1e7, 1e7, 1), 0.25, 1e-7);
  // Symmetric in the two sides.
  EXPECT_DOUBLE_EQ(element_to_parallel_rectangle_corner(1, 2, 1.5), element_to_parallel_rectangle_corner(2, 1, 1.5));
}

TEST(Howell, OffsetParallelCornerSumReducesToDirectlyOpposed) {
  for (double c : {0.5, 1.0, 2.0, 10.0})
    EXPECT_NEAR(parallel_rectangles({0, 1}, {0, 1}, {0, 1}, {0, 1}, c), parallel_opposed_rectangles(1, 1, c), 1e-15);
  // Translating both rectangles together changes nothing.
  EXPECT_NEAR(parallel_rectangles({3, 5}, {-1, 0.5}, {3, 5}, {-1, 0.5}, 0.7), parallel_opposed_rectangles(2, 1.5, 0.7), 1e-15);
}

TEST(Howell, OffsetParallelCornerSumIsAdditiveAndReciprocal) {
  const double whole = parallel_rectangles({0, 1}, {0, 2}, {0.5, 3}, {-1, 1}, 1.3);
  const double left = parallel_rectangles({0, 1}, {0, 2}, {0.5, 1.7}, {-1, 1}, 1.3);
  const double right = parallel_rectangles({0, 1}, {0, 2}, {1.7, 3}, {-1, 1}, 1.3);
  EXPECT_NEAR(whole, left + right, 1e-15);
  // A_1 F_12 = A_2 F_21 with the roles swapped (the formula is symmetric under z → gap − z).
  const double f21 = parallel_rectangles({0.5, 3}, {-1, 1}, {0, 1}, {0, 2}, 1.3);
  EXPECT_NEAR(2.0 * whole, 5.0 * f21, 1e-15);
}

TEST(Howell, PerpendicularCornerSumReducesToASharedEdge) {
  EXPECT_NEAR(perpendicular_rectangles({0, 1}, {0, 1}, {0, 1}, {0, 1}), perpendicular_rectangles_shared_edge(1, 1, 1), 1e-15);
  EXPECT_NEAR(perpendicular_rectangles({0, 1}, {0, 1}, {0, 2}, {0, 1}), perpendicular_rectangles_shared_edge(1, 1, 2), 1e-15);
  EXPECT_NEAR(perpendicular_rectangles({0, 2}, {0, 1}, {0, 1}, {0, 1}), perpendicular_rectangles_shared_edge(1, 2, 1), 1e-15);
}

TEST(Howell, PerpendicularCornerSumIsAdditiveAndReciprocal) {
  // Split the receiver along the axis and away from it.
  const double whole = perpendicular_rectangles({0.2, 1}, {0, 1}, {0, 2}, {-0.5, 1.5});
  const double near_axis = perpendicular_rectangles({0.2, 1}, {0, 1}, {0, 0.7}, {-0.5, 1.5});
  const double far = perpendicular_rectangles({0.2, 1}, {0, 1}, {0.7, 2}, {-0.5, 0.3});
  const double far_rest = perpendicular_rectangles({0.2, 1}, {0, 1}, {0.7, 2}, {0.3, 1.5});
  EXPECT_NEAR(whole, near_axis + far + far_rest, 1e-15);
  const double f21 = perpendicular_rectangles({0, 2}, {-0.5, 1.5}, {0.2, 1}, {0, 1});
  EXPECT_NEAR(0.8 * whole, 4.0 * f21, 1e-15);
}

}  // namespace
}  // namespace radbake::formfactor::exact::howell
