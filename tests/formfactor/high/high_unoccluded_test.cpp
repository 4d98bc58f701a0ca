// Where nothing can stand between two patches, high is the exact unoccluded factor itself: bit for
// bit the exact-unoccluded matrix, and no ray cast.
#include <gtest/gtest.h>

#include "ff_test_scenes.h"
#include "formfactor/exact/howell.h"
#include "formfactor/exact_matrix.h"
#include "formfactor/high/high.h"

namespace radbake::formfactor {
namespace {

// The unit cube's inside cut k × k per face, without its ceiling: an empty convex room.
FormFactorScene open_shell(int k) {
  FormFactorScene s = testing::closed_cube(k);
  s.patches.erase(s.patches.begin() + k * k, s.patches.begin() + 2 * k * k);
  return s;
}

void expect_exact_and_rayless(const FormFactorScene& s) {
  HighStats stats;
  const FormFactorMatrix high = high_form_factors(s, {}, &stats);
  const FormFactorMatrix exact = exact_unoccluded_form_factors(s);
  EXPECT_EQ(high.patch_count, exact.patch_count);
  EXPECT_TRUE(high.values == exact.values);  // every entry, to the last bit
  EXPECT_EQ(stats.rays, 0u);
  EXPECT_EQ(stats.pairs_traced, 0u);
  EXPECT_GT(stats.pairs_exchanging, 0u);
}

TEST(HighUnoccluded, OpenShellIsExactUnoccludedBitForBit) { expect_exact_and_rayless(open_shell(6)); }

TEST(HighUnoccluded, ClosedCubeIsExactAndItsRowsSumToOne) {
  const FormFactorScene s = testing::closed_cube(4);
  expect_exact_and_rayless(s);
  const FormFactorMatrix f = high_form_factors(s);
  for (int i = 0; i < f.patch_count; ++i) {
    double row = 0.0;
    for (int j = 0; j < f.patch_count; ++j) row += f(i, j);
    EXPECT_NEAR(row, 1.0, 1e-9) << i;
  }
}

TEST(HighUnoccluded, AnOccluderBesideThePairCostsNoRay) {
  // Beside the squares (x from 2 to 3), outside the box the pair spans: Howell's value, no ray.
  FormFactorScene s = testing::parallel_squares(1.0);
  s.occluders.push_back(testing::square_occluder(2.0, 0.0, 1.0, 0.5));
  HighStats stats;
  const FormFactorMatrix f = high_form_factors(s, {}, &stats);
  EXPECT_NEAR(f(0, 1), 0.199824896, 1e-9);
  EXPECT_EQ(f(0, 1), exact_unoccluded_form_factors(testing::parallel_squares(1.0))(0, 1));
  EXPECT_EQ(stats.rays, 0u);
}

TEST(HighUnoccluded, APatchWithoutAreaExchangesNothingInEitherMethod) {
  // A square squashed to a segment on the floor of the open shell: its row and column are exactly
  // zero in both methods (not 0 / 0), and the other rows are those of the shell without it.
  FormFactorScene s = open_shell(3);
  const FormFactorMatrix without = exact_unoccluded_form_factors(s);
  PatchPolygon flat = s.patches[4];
  for (glm::dvec3& v : flat.vertices) v.y = flat.centroid.y;  // all on one line across the patch
  flat.area = 0.0;
  s.patches.push_back(flat);
  const int last = static_cast<int>(s.patches.size()) - 1;
  expect_exact_and_rayless(s);
  const FormFactorMatrix f = exact_unoccluded_form_factors(s);
  for (int i = 0; i <= last; ++i) {
    EXPECT_EQ(f(last, i), 0.0) << i;
    EXPECT_EQ(f(i, last), 0.0) << i;
    if (i == last) continue;
    for (int j = 0; j < last; ++j) EXPECT_EQ(f(i, j), without(i, j)) << i << "," << j;
  }
}

TEST(HighUnoccluded, ParametersAreChecked) {
  HighOptions o;
  o.samples_per_pair = 15;
  EXPECT_THROW(high_form_factors(testing::parallel_squares(1.0), o), std::invalid_argument);
  o.samples_per_pair = 16;
  o.quadrature.order = 0;
  EXPECT_THROW(high_form_factors(testing::parallel_squares(1.0), o), std::invalid_argument);
  o.quadrature.order = 8;
  o.threads = -1;
  EXPECT_THROW(high_form_factors(testing::parallel_squares(1.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::formfactor
