// The ray caster against Howell's exact values. Unoccluded, every visibility is exactly 1, so the
// error is that of the jittered quadrature of the exact point-to-polygon kernel over the emitter:
// random, falling like 1/N for a smooth kernel (each of the N strata contributes an error of order
// its width, 1/√N, times the kernel's gradient, and the N errors add up like √N, over N). The
// bounds below are about twice the worst measured over seeds 1 … 10 (figures in each test).
#include <gtest/gtest.h>

#include "ff_test_scenes.h"
#include "formfactor/exact/howell.h"
#include "raycast_test_support.h"

namespace radbake::formfactor {
namespace {

namespace howell = exact::howell;

TEST(RaycastHowell, ParallelSquaresAtThreeGaps) {
  struct Case {
    double gap, exact;
    double mean16, max16, mean64, max64;  // bounds
  };
  // Measured mean (max) over the seeds, at 16 and at 64 samples:
  //   gap 0.5: 1.85 % (5.6 %), 0.47 % (1.4 %); gap 1: 1.1 % (3.3 %), 0.27 % (0.84 %);
  //   gap 2: 0.43 % (1.3 %), 0.10 % (0.33 %). Closer squares: steeper kernel, larger error.
  for (const Case c : {Case{0.5, 0.415253284, 0.04, 0.11, 0.01, 0.03}, Case{1.0, 0.199824896, 0.025, 0.07, 0.006, 0.018},
                       Case{2.0, 0.068589589, 0.01, 0.03, 0.0025, 0.007}}) {
    ASSERT_NEAR(howell::parallel_opposed_rectangles(1, 1, c.gap), c.exact, 1e-9);
    const FormFactorScene s = testing::parallel_squares(c.gap);
    const testing::SeedErrors e16 = testing::over_seeds(s, 0, 1, c.exact, 16);
    const testing::SeedErrors e64 = testing::over_seeds(s, 0, 1, c.exact, 64);
    EXPECT_LT(e16.mean, c.mean16) << c.gap;
    EXPECT_LT(e16.max, c.max16) << c.gap;
    EXPECT_LT(e64.mean, c.mean64) << c.gap;
    EXPECT_LT(e64.max, c.max64) << c.gap;
  }
}

TEST(RaycastHowell, PerpendicularSquaresSharingAnEdge) {
  // The kernel rises to ½ at the shared edge, so the strata next to it carry the error: measured
  // 3.6 % (9.7 %) at 16, 0.92 % (2.4 %) at 64.
  const double exact = howell::perpendicular_rectangles_shared_edge(1, 1, 1);
  const FormFactorScene s = testing::perpendicular_squares();
  const testing::SeedErrors e16 = testing::over_seeds(s, 0, 1, exact, 16);
  const testing::SeedErrors e64 = testing::over_seeds(s, 0, 1, exact, 64);
  EXPECT_LT(e16.mean, 0.07);
  EXPECT_LT(e16.max, 0.2);
  EXPECT_LT(e64.mean, 0.02);
  EXPECT_LT(e64.max, 0.05);
  // F_10 is F_01 by reciprocity (equal areas), to the last bit.
  const FormFactorMatrix f = raycast_form_factors(s, testing::samples(16));
  EXPECT_EQ(f(1, 0), f(0, 1));
}

TEST(RaycastHowell, WallReachingBelowTheFloorIsClippedToItsUpperHalf) {
  // The floor [0, 1]² (z = 0, facing +z) and the wall x = 0 from z = −1 to 1 (facing +x): only the
  // wall's upper half exchanges with the floor, so F(floor → wall) is Howell's shared-edge value
  // and F(wall → floor) half of it (the wall's area is 2). Both orders, so that the clipped part is
  // once the sampled patch i and once the receiver j.
  const double exact = howell::perpendicular_rectangles_shared_edge(1, 1, 1);
  const PatchPolygon floor = testing::make_patch(testing::parallelogram({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  const PatchPolygon wall = testing::make_patch(testing::parallelogram({0, 0, -1}, {0, 1, 0}, {0, 0, 2}));
  FormFactorScene floor_first, wall_first;
  floor_first.patches = {floor, wall};
  wall_first.patches = {wall, floor};
  // Bounds as for the perpendicular squares at 64 samples.
  EXPECT_LT(testing::over_seeds(floor_first, 0, 1, exact, 64).max, 0.05);
  EXPECT_LT(testing::over_seeds(wall_first, 1, 0, exact, 64).max, 0.05);
  EXPECT_LT(testing::over_seeds(wall_first, 0, 1, exact / 2, 64).max, 0.05);
}

TEST(RaycastHowell, CubeFacesOppositeAndAdjacent) {
  // One patch a face, 64 samples: each factor within the bounds above (opposite faces are squares
  // at gap 1, adjacent ones share an edge), and rows within the sum of five such errors of 1.
  const FormFactorScene s = testing::closed_cube(1);
  const double opposite = howell::parallel_opposed_rectangles(1, 1, 1);
  const double adjacent = howell::perpendicular_rectangles_shared_edge(1, 1, 1);
  RaycastStats stats;
  const FormFactorMatrix f = raycast_form_factors(s, testing::samples(64), &stats);
  for (int i = 0; i < 6; ++i) {
    double row = 0.0;
    for (int j = 0; j < 6; ++j) {
      row += f(i, j);
      if (j == i) {
        EXPECT_EQ(f(i, j), 0.0);
        continue;
      }
      const double exact = j == (i ^ 1) ? opposite : adjacent;  // faces come in opposite pairs
      EXPECT_NEAR(f(i, j), exact, (j == (i ^ 1) ? 0.018 : 0.05) * exact) << i << "→" << j;
    }
    EXPECT_NEAR(row, 1.0, 0.03) << i;
  }
  // 15 pairs, none facing away; each sees the other from all 64 points: 64 × 64 rays a pair.
  EXPECT_EQ(stats.pairs, 15u);
  EXPECT_EQ(stats.pairs_facing_away, 0u);
  EXPECT_EQ(stats.pairs_traced, 15u);
  EXPECT_EQ(stats.rays, 15u * 64u * 64u);
}

}  // namespace
}  // namespace radbake::formfactor
