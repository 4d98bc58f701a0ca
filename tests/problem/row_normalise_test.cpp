// Rows above 1 scaled to 1 with what it cost; rows at or below 1 untouched, bit for bit.
#include "problem/row_normalise.h"

#include <gtest/gtest.h>

namespace radbake {
namespace {

// Three patches, areas 1, 2, 4, reciprocal factors (A_i F_ij = A_j F_ji) with row sums 0.9, 0.5
// and 0.25 + 0.1: every row possible.
RadiosityProblem possible() {
  RadiosityProblem p;
  p.patch_count = 3;
  p.area = {1, 2, 4};
  p.form_factors = {0.0,  0.5,   0.4,   //
                    0.25, 0.0,   0.25,  //
                    0.1,  0.125, 0.0};
  p.reflectance = {0.5, 0.5, 0.5};
  p.emission = {1, 0, 0};
  return p;
}

TEST(RowNormalise, RowsAtOrBelowOneAreLeftBitForBitAndReportedAsNothing) {
  RadiosityProblem p = possible();
  p.form_factors[2] = 0.5;  // row 0 sums to exactly 1: still possible
  const std::vector<double> before = p.form_factors;
  const RowNormalisation r = normalise_rows(p);
  EXPECT_EQ(p.form_factors, before);
  EXPECT_EQ(r.rows, 0u);
  EXPECT_EQ(r.max_excess, 0.0);
  EXPECT_EQ(r.removed_energy_fraction, 0.0);
  EXPECT_EQ(r.max_reciprocity_change, 0.0);
  EXPECT_EQ(r.max_row_sum_before, 1.0);
  EXPECT_EQ(r.max_row_sum_after, 1.0);
}

TEST(RowNormalise, ARowAboveOneIsScaledToOneAndTheCostMeasured) {
  RadiosityProblem p = possible();
  p.form_factors[1] = 0.85;  // row 0: 0.85 + 0.4 = 1.25, an overestimate
  const RowNormalisation r = normalise_rows(p);
  EXPECT_EQ(r.rows, 1u);
  EXPECT_DOUBLE_EQ(r.max_row_sum_before, 1.25);
  EXPECT_DOUBLE_EQ(r.max_row_sum_after, 1.0);
  EXPECT_DOUBLE_EQ(r.max_excess, 0.25);
  EXPECT_DOUBLE_EQ(p.F(0, 1), 0.68);
  EXPECT_DOUBLE_EQ(p.F(0, 2), 0.32);
  EXPECT_EQ(p.F(1, 0), 0.25);  // the other rows as they were
  EXPECT_EQ(p.F(2, 1), 0.125);
  // Σ A_i r_i = 1·1.25 + 2·0.5 + 4·0.225 = 3.15, of which A_0 · 0.25 is removed.
  EXPECT_DOUBLE_EQ(r.removed_energy_fraction, 0.25 / 3.15);
  // Row 0 scaled by 0.8, the others by 1: A_0 F_0j / A_j F_j0 moved by 1/0.8 − 1 (seen from row j).
  EXPECT_DOUBLE_EQ(r.max_reciprocity_change, 0.25);
}

}  // namespace
}  // namespace radbake
