// Occluders between parallel unit squares at gap 1: a full-size occluder hides everything exactly,
// a half-size one leaves a value strictly between 0 and the unoccluded one and close to the exact
// shadowed value (occluded_squares_reference.h), and symmetric scenes agree.
#include <gtest/gtest.h>

#include <cmath>

#include "ff_test_scenes.h"
#include "formfactor/exact/howell.h"
#include "occluded_squares_reference.h"
#include "raycast_test_support.h"

namespace radbake::formfactor {
namespace {

FormFactorScene with_occluder(const testing::SquareOccluder& o) {
  FormFactorScene s = testing::parallel_squares(1.0);
  s.occluders.push_back(testing::square_occluder(o.x, o.y, o.side, o.height));
  return s;
}

TEST(RaycastOccluder, FullSizeOccluderGivesExactlyZero) {
  // Every segment from the inside of one square to the inside of the other crosses the plane
  // z = ½ inside the unit square (the midpoint of two inside points), so every ray is blocked,
  // robustly even through the occluder's split diagonal; the kernels are positive, so rays are cast.
  const FormFactorScene s = with_occluder({0.0, 0.0, 1.0, 0.5});
  for (int n : {4, 16, 64})
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      RaycastStats stats;
      const FormFactorMatrix f = raycast_form_factors(s, testing::samples(n, seed), &stats);
      EXPECT_EQ(f(0, 1), 0.0) << n << " seed " << seed;
      EXPECT_EQ(f(1, 0), 0.0) << n << " seed " << seed;
      EXPECT_EQ(stats.rays, static_cast<std::uint64_t>(n) * n);
    }
}

TEST(RaycastOccluder, HalfSizeOccluderLiesBetweenZeroAndUnoccluded) {
  // The exact value is 0.099506 (the shadowed-kernel quadrature) against 0.199825 unoccluded.
  const testing::SquareOccluder o{0.25, 0.25, 0.5, 0.5};
  const double exact = testing::occluded_squares_factor(1.0, o);
  EXPECT_NEAR(exact, 0.099506295, 1e-8);
  const FormFactorScene s = with_occluder(o);
  for (int n : {16, 64})
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      const FormFactorMatrix f = raycast_form_factors(s, testing::samples(n, seed));
      const double unoccluded = raycast_form_factors(testing::parallel_squares(1.0), testing::samples(n, seed))(0, 1);
      EXPECT_GT(f(0, 1), 0.0);
      EXPECT_LT(f(0, 1), unoccluded);
    }
  // Close to the exact value: measured 1.3 % mean, 2.7 % worst over 10 seeds at 64 samples, and the
  // mean over seeds within 0.5 % (the weighted visible fraction is a ratio estimate, biased only at
  // order 1/N).
  const testing::SeedErrors e = testing::over_seeds(s, 0, 1, exact, 64);
  EXPECT_LT(e.mean, 0.03);
  EXPECT_LT(e.max, 0.06);
  EXPECT_NEAR(e.average, exact, 0.015 * exact);
}

TEST(RaycastOccluder, RotatedSceneGivesTheSameValues) {
  // Turning the whole scene a quarter about the vertical axis through the squares' centres moves
  // every sample point with it (the samplers follow the vertex order), so the same segments are
  // traced in turned coordinates: equal to rounding.
  const FormFactorScene s = with_occluder({0.35, 0.2, 0.5, 0.5});
  const FormFactorScene turned = testing::transformed(s, [](const glm::dvec3& p) { return glm::dvec3(1.0 - p.y, p.x, p.z); });
  for (int n : {16, 64}) {
    const FormFactorMatrix a = raycast_form_factors(s, testing::samples(n, 7));
    const FormFactorMatrix b = raycast_form_factors(turned, testing::samples(n, 7));
    EXPECT_NEAR(b(0, 1), a(0, 1), 1e-12 * a(0, 1)) << n;
    EXPECT_NEAR(b(1, 0), a(1, 0), 1e-12 * a(1, 0)) << n;
  }
}

TEST(RaycastOccluder, MirroredOccludersAgreeWithinTheSamplingError) {
  // Shifted by +0.1 or −0.1 in x: mirror images with the same exact value (0.104242). Mirroring
  // reverses orientation, so the samples do not follow: the two agree within the sampling error,
  // measured 1.2 % mean over 10 seeds at 64 samples for each.
  const double exact = testing::occluded_squares_factor(1.0, {0.35, 0.25, 0.5, 0.5});
  EXPECT_NEAR(exact, testing::occluded_squares_factor(1.0, {0.15, 0.25, 0.5, 0.5}), 1e-12);
  const testing::SeedErrors right = testing::over_seeds(with_occluder({0.35, 0.25, 0.5, 0.5}), 0, 1, exact, 64);
  const testing::SeedErrors left = testing::over_seeds(with_occluder({0.15, 0.25, 0.5, 0.5}), 0, 1, exact, 64);
  EXPECT_LT(right.mean, 0.03);
  EXPECT_LT(left.mean, 0.03);
  EXPECT_NEAR(right.average, left.average, 0.02 * exact);
}

}  // namespace
}  // namespace radbake::formfactor
