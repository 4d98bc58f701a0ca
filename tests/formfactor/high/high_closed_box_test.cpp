// A closed room with a block on its floor: the unit cube cut 8 × 8 per face and a 0.25-cube block
// whose footprint covers exactly four floor patches. Every patch the block does not cover lives
// in a closed scene (row sum 1); the four under it see nothing (row and column exactly 0).
//
// The row-sum bound: every term of a row is F^exact_ij · V_ij, the exact factor good to 1e-10
// and V_ij exactly 1 for the pairs the blocker test lets through. Only the traced pairs carry a
// sampled V in [0, 1], whose error is at most 1 each, so |Σ_j F_ij − 1| ≤ 1e-9 + T_i, T_i the
// row's traced share Σ_{j traced} F^exact_ij. A blocker the test missed (V = 1 where something
// hides) or a wrong kernel shows as a row outside it. The sampling errors of different pairs
// cancel in part, so the rows' mean error must also be far inside the mean traced share (measured
// 1e-6 against 0.14 at 16 samples; asserted below 1 % of it).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ff_test_scenes.h"
#include "formfactor/exact/prepared_polygon.h"
#include "formfactor/exact_matrix.h"
#include "formfactor/high/blocker_index.h"
#include "formfactor/high/high.h"

namespace radbake::formfactor {
namespace {

constexpr int kCells = 8;

FormFactorScene room_with_block() {
  FormFactorScene s = testing::closed_cube(kCells);
  testing::add_box_on_floor(s, 0.25, 0.5, 0.25, 0.5, 0.25, 2);
  return s;
}

bool under_block(int i) {  // floor cells (a, b) with a, b in {2, 3}: patch b·8 + a of face 0
  if (i >= kCells * kCells) return false;
  const int a = i % kCells, b = i / kCells;
  return a >= 2 && a <= 3 && b >= 2 && b <= 3;
}

TEST(HighClosedBox, RowsSumToOneWithinTheTracedShareAndCoveredPatchesSeeNothing) {
  const FormFactorScene s = room_with_block();
  HighOptions o;
  o.samples_per_pair = 16;
  HighStats stats;
  const FormFactorMatrix f = high_form_factors(s, o, &stats);
  EXPECT_GT(stats.pairs_traced, 0u);

  // Which pairs were traced, from the same blocker test the method runs.
  const FormFactorMatrix exact = exact_unoccluded_form_factors(s);
  const high::BlockerIndex blockers(s, 1e-9 * scene_diagonal(s));
  const int n = f.patch_count;
  std::vector<double> traced_share(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j || exact(i, j) == 0.0) continue;
      const exact::PreparedPolygon pi(s.patches[static_cast<std::size_t>(i)].vertices);
      const exact::PreparedPolygon pj(s.patches[static_cast<std::size_t>(j)].vertices);
      if (blockers.may_block(pi.vertices(), pi.plane(), i, pj.vertices(), pj.plane(), j))
        traced_share[static_cast<std::size_t>(i)] += exact(i, j);
    }

  double mean_error = 0.0, mean_share = 0.0;
  int rows = 0;
  for (int i = 0; i < n; ++i) {
    double row = 0.0, column = 0.0;
    for (int j = 0; j < n; ++j) {
      row += f(i, j);
      column += f(j, i);
    }
    if (under_block(i)) {
      EXPECT_EQ(row, 0.0) << i;
      EXPECT_EQ(column, 0.0) << i;
      continue;
    }
    const double share = traced_share[static_cast<std::size_t>(i)];
    EXPECT_NEAR(row, 1.0, 1e-9 + share) << i;
    mean_error += (row - 1.0);
    mean_share += share;
    ++rows;
  }
  mean_error /= rows;
  mean_share /= rows;
  EXPECT_LT(std::fabs(mean_error), 0.01 * mean_share);
  RecordProperty("mean_row_error", std::to_string(mean_error));
  RecordProperty("mean_traced_share", std::to_string(mean_share));
}

TEST(HighClosedBox, ReciprocityHoldsToRounding) {
  const FormFactorScene s = room_with_block();
  HighOptions o;
  o.samples_per_pair = 4;
  const FormFactorMatrix f = high_form_factors(s, o);
  for (int i = 0; i < f.patch_count; ++i)
    for (int j = i + 1; j < f.patch_count; ++j) {
      const double a = s.patches[static_cast<std::size_t>(i)].area * f(i, j);
      const double b = s.patches[static_cast<std::size_t>(j)].area * f(j, i);
      ASSERT_LE(std::fabs(a - b), 4e-16 * std::max(a, b)) << i << " " << j;
    }
}

TEST(HighClosedBox, ThreadCountNeverChangesTheNumbers) {
  const FormFactorScene s = room_with_block();
  HighOptions one, two;
  one.samples_per_pair = two.samples_per_pair = 4;
  one.threads = 1;
  two.threads = 2;
  EXPECT_TRUE(high_form_factors(s, one).values == high_form_factors(s, two).values);
}

}  // namespace
}  // namespace radbake::formfactor
