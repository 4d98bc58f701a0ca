// The rays visibility of the high method (high_clip_test.cpp has the default, clip).
// Parallel unit squares at gap 1 with a square blocker between them: complete blocking gives
// exactly 0, a half-size blocker the shadowed-kernel quadrature (occluded_squares_reference.h)
// within a sampling error that falls as the visibility samples rise; reciprocity to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "ff_test_scenes.h"
#include "formfactor/high/high.h"
#include "occluded_squares_reference.h"

namespace radbake::formfactor {
namespace {

FormFactorScene with_occluder(const testing::SquareOccluder& o) {
  FormFactorScene s = testing::parallel_squares(1.0);
  s.occluders.push_back(testing::square_occluder(o.x, o.y, o.side, o.height));
  return s;
}

HighOptions samples(int n, std::uint32_t seed) {
  HighOptions o;
  o.visibility = HighVisibility::rays;
  o.samples_per_pair = n;
  o.seed = seed;
  return o;
}

// Mean relative error of F_01 over seeds 1 … seeds.
double mean_error(const FormFactorScene& s, double exact, int n, int seeds) {
  double mean = 0.0;
  for (int seed = 1; seed <= seeds; ++seed)
    mean += std::fabs(high_form_factors(s, samples(n, static_cast<std::uint32_t>(seed)))(0, 1) - exact) / exact / seeds;
  return mean;
}

TEST(HighOccluder, CompleteBlockingGivesExactlyZero) {
  const FormFactorScene s = with_occluder({0.0, 0.0, 1.0, 0.5});
  for (int n : {1, 4, 16}) {
    HighStats stats;
    const FormFactorMatrix f = high_form_factors(s, samples(n, 3), &stats);
    EXPECT_EQ(f(0, 1), 0.0) << n;
    EXPECT_EQ(f(1, 0), 0.0) << n;
    EXPECT_EQ(stats.pairs_traced, 1u);
    EXPECT_EQ(stats.rays, static_cast<std::uint64_t>(n) * n);
  }
}

TEST(HighOccluder, HalfSizeBlockerMatchesTheShadowedQuadrature) {
  const testing::SquareOccluder o{0.25, 0.25, 0.5, 0.5};
  const double exact = testing::occluded_squares_factor(1.0, o);  // 0.099506 of 0.199825 unoccluded
  const FormFactorScene s = with_occluder(o);
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const FormFactorMatrix f = high_form_factors(s, samples(64, seed));
    EXPECT_NEAR(f(0, 1), exact, 0.05 * exact) << seed;
    // Unit areas: F_10 = F_01 from the same product.
    EXPECT_EQ(f(1, 0), f(0, 1));
  }
}

TEST(HighOccluder, ErrorFallsAsTheSamplesRise) {
  // An off-centre blocker, so that no symmetry makes a coarse estimate exact by luck.
  const testing::SquareOccluder o{0.35, 0.2, 0.5, 0.5};
  const double exact = testing::occluded_squares_factor(1.0, o);
  const FormFactorScene s = with_occluder(o);
  const double e4 = mean_error(s, exact, 4, 10), e16 = mean_error(s, exact, 16, 10), e64 = mean_error(s, exact, 64, 10);
  EXPECT_LT(e16, e4);
  EXPECT_LT(e64, e16);
  EXPECT_LT(e64, 0.03);
  RecordProperty("mean_error_4_16_64", std::to_string(e4) + " " + std::to_string(e16) + " " + std::to_string(e64));
}

TEST(HighOccluder, ReciprocityHoldsToRoundingForUnequalPatches) {
  // A 1 × 0.5 receiver: A_0 F_01 and A_1 F_10 are one product divided and multiplied back, so they
  // differ by at most a few units in the last place.
  FormFactorScene s;
  s.patches.push_back(testing::make_patch(testing::parallelogram({0, 0, 0}, {1, 0, 0}, {0, 1, 0})));
  s.patches.push_back(testing::make_patch(testing::parallelogram({0, 0, 1}, {0, 0.5, 0}, {1, 0, 0})));
  s.occluders.push_back(testing::square_occluder(0.3, 0.1, 0.4, 0.5));
  HighStats stats;
  const FormFactorMatrix f = high_form_factors(s, samples(16, 1), &stats);
  EXPECT_EQ(stats.pairs_traced, 1u);
  const double a = s.patches[0].area * f(0, 1), b = s.patches[1].area * f(1, 0);
  EXPECT_GT(a, 0.0);
  EXPECT_LE(std::fabs(a - b), 4e-16 * a);
}

}  // namespace
}  // namespace radbake::formfactor
