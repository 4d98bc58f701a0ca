#include <gtest/gtest.h>

#include "lightmap/patch_interpolation.h"

namespace radbake::lightmap {
namespace {

glm::dvec2 bilinear(const PatchPolygon& q, double s, double t) {
  return (1 - s) * (1 - t) * q.corners[0] + s * (1 - t) * q.corners[1] + s * t * q.corners[2] + (1 - s) * t * q.corners[3];
}

// Inverting the forward bilinear map: at the image of (s, t) the weights are those of (s, t).
TEST(InterpolationWeights, InvertTheBilinearMapOfSkewedAndTaperedQuads) {
  const PatchPolygon quads[] = {
      {{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}, 4},                    // square
      {{{{0, 0}, {4, 1}, {5, 5}, {1, 4}}}, 4},                    // parallelogram (the equation is linear)
      {{{{0, 0}, {6, 0}, {4, 3}, {2, 3}}}, 4},                    // trapezoid
      {{{{0.3, 0.1}, {5.2, -0.7}, {6.1, 4.4}, {-0.2, 3.1}}}, 4},  // general convex quad
      {{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}}, 4},                    // clockwise
  };
  for (const PatchPolygon& quad : quads)
    for (double s : {0.0, 0.1, 0.5, 0.77, 1.0})
      for (double t : {0.0, 0.3, 0.5, 0.9, 1.0}) {
        const auto w = interpolation_weights(quad, bilinear(quad, s, t));
        EXPECT_NEAR(w[0], (1 - s) * (1 - t), 1e-12);
        EXPECT_NEAR(w[1], s * (1 - t), 1e-12);
        EXPECT_NEAR(w[2], s * t, 1e-12);
        EXPECT_NEAR(w[3], (1 - s) * t, 1e-12);
        EXPECT_TRUE(contains(quad, bilinear(quad, s, t)));
      }
}

TEST(InterpolationWeights, BarycentricOnATriangle) {
  const PatchPolygon triangle{{{{1, 1}, {5, 1}, {1, 3}, {0, 0}}}, 3};
  // (2, 2) = 0.25·(1,1) + 0.25·(5,1) + 0.5·(1,3).
  const auto w = interpolation_weights(triangle, {2, 2});
  EXPECT_NEAR(w[0], 0.25, 1e-15);
  EXPECT_NEAR(w[1], 0.25, 1e-15);
  EXPECT_NEAR(w[2], 0.5, 1e-15);
  EXPECT_EQ(w[3], 0.0);
}

TEST(Contains, InsideOnTheEdgeAndOutside) {
  const PatchPolygon triangle{{{{0, 0}, {4, 0}, {0, 4}, {0, 0}}}, 3};
  EXPECT_TRUE(contains(triangle, {1, 1}));
  EXPECT_TRUE(contains(triangle, {2, 2}));  // on the hypotenuse
  EXPECT_TRUE(contains(triangle, {0, 0}));  // a corner
  EXPECT_FALSE(contains(triangle, {2.01, 2}));
  EXPECT_FALSE(contains(triangle, {-0.01, 1}));
}

}  // namespace
}  // namespace radbake::lightmap
