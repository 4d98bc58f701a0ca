// Form factors at 8 bits on a scene of thousands of patches: the cube [0, 60]³, its faces cut into
// 12², 15², 20², 30², 20² and 15² square cells (sides 5, 4, 3, 2, 3, 4; 2294 patches, Howell's
// exact factors), lit by four ceiling cells, ρ = 0.7. Unequal areas matter: with equal ones a
// closed room's column sums 2^s · 1 are integers, and the rounding keeps every column's energy
// exactly. A column's mantissas share one binary point set by its largest factor (≈ 0.2 for a cell
// at an edge), so far factors (≈ cell area / (π 60²) and less) fall below one LSB and many
// quantise to 0.
//
// What the bits allow, derived:
//  - per entry |F^q − F| ≤ 2^-s_i, and the quantiser's choice of s_i keeps the column's largest
//    factor in the top bit: 2^-s_i ≤ 2 F_max,i / (2^b − ½);
//  - per column, rounding up by largest remainder while that helps leaves the energy off by at
//    most one entry's worth: |Σ_j A_j (F^q_ji − F_ji)| / A_i ≤ A_max 2^-s_i / A_i (½ A_max, and
//    ½ more for an entry clamped at the top mantissa);
//  - the solve then loses or gains ρ Σ_k (c_k − 1) A u_k over its shots (closed_room_balance.h),
//    at most ρ ε X, ε bounded by the report's max_column_energy_error plus the room's own closure;
//  - per value, testing::fixed_error_bound (which carries (K − K_q) B* exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fixed/fixed_solve.h"
#include "stability/closed_room_balance.h"
#include "stability/rectangle_room.h"
#include "stability/reference_solution.h"
#include "stability/solve_checks.h"
#include "support/fixed_error_bound.h"

namespace radbake::stability {
namespace {

constexpr double kReflectance = 0.7;
constexpr int kCellsPerFace[6] = {12, 15, 20, 30, 20, 15};

const RadiosityProblem& room() {
  static const RadiosityProblem p = [] {
    std::vector<AxisRectangle> patches;
    const std::vector<AxisRectangle> faces = cube_faces(60);
    for (std::size_t f = 0; f < faces.size(); ++f) cut_into_grid(faces[f], kCellsPerFace[f], kCellsPerFace[f], patches);
    std::vector<double> emission(patches.size(), 0.0);
    const std::size_t ceiling = patches.size() - 15 * 15;
    for (int a : {6, 7})
      for (int b : {6, 7}) emission[ceiling + static_cast<std::size_t>(a * 15 + b)] = 1.0;
    return rectangle_problem(patches, kReflectance, emission);
  }();
  return p;
}

const ReferenceSolution& reference() {
  static const ReferenceSolution r = reference_solution(room());
  return r;
}

struct ColumnFacts {
  std::uint64_t nonzero = 0, below_one_lsb = 0;  // exact entries > 0; those under 2^-s of their column
  double energy_error_allowed = 0;               // max_i A_max 2^-s_i / A_i
  double energy_error_allowed_by_bits = 0;       // max_i 2 A_max F_max,i / ((2^b − ½) A_i)
  double closure = 0;                            // max_i |Σ_j A^q_j F_ji / A^q_i − 1|, exact F
};

ColumnFacts column_facts(const RadiosityProblem& p, const QuantisedScene& q) {
  ColumnFacts facts;
  const int n = p.patch_count;
  const double area_max = *std::max_element(q.area.begin(), q.area.end());
  for (int i = 0; i < n; ++i) {
    const double lsb = std::ldexp(1.0, -q.shift[static_cast<std::size_t>(i)]);
    double largest = 0, carried = 0;
    for (int j = 0; j < n; ++j) {
      const double f = p.F(j, i);
      largest = std::max(largest, f);
      carried += q.area[static_cast<std::size_t>(j)] * f;
      if (f > 0) ++facts.nonzero;
      if (f > 0 && f < lsb) ++facts.below_one_lsb;
    }
    const double a = q.area[static_cast<std::size_t>(i)];
    facts.energy_error_allowed = std::max(facts.energy_error_allowed, area_max * lsb / a);
    facts.energy_error_allowed_by_bits = std::max(facts.energy_error_allowed_by_bits,
                                                  2 * area_max * largest / ((std::ldexp(1.0, q.form_factor_bits) - 0.5) * a));
    facts.closure = std::max(facts.closure, std::abs(carried / a - 1.0));
  }
  return facts;
}

void expect_bits_bound_holds(int bits) {
  const std::string name = "form-factor bits " + std::to_string(bits) + ", 2294 patches";
  const RadiosityProblem& p = room();
  const QuantisedScene q = quantise(p, {bits, 30});
  const ColumnFacts facts = column_facts(p, q);
  EXPECT_LE(facts.energy_error_allowed, facts.energy_error_allowed_by_bits) << name;  // the shift rule
  EXPECT_LE(q.max_column_energy_error, facts.energy_error_allowed) << name;           // the rounding rule
  // Closed up to the area units' rounding: A^q_j / A^q_i is off A_j / A_i by ½ unit of each, so
  // Σ_j A^q_j F_ji / A^q_i = Σ_j F_ij (1 + α_j) / (1 + α_i) with |α| ≤ ½ / min A^q.
  const double area_min = *std::min_element(q.area.begin(), q.area.end());
  EXPECT_LE(facts.closure, closure_error(p) + 1.0 / (area_min - 0.5)) << name;

  FixedSolveOptions o;
  o.tolerance = 1e-6;
  o.max_shots = 10'000'000;
  o.record_shooters = true;
  const FixedSolveResult f = solve_fixed(q, o);
  expect_sane(q, f, name);
  EXPECT_EQ(f.report.stop, fw::StopReason::converged) << name;

  // The energy account: what the columns lost or made is the only gap, and the report bounds it.
  const ClosedRoomBalance balance = closed_room_balance(q, f);
  EXPECT_LE(balance.column_spread, q.max_column_energy_error + facts.closure) << name;
  EXPECT_LE(balance.identity_gap, balance.identity_bound) << name;

  const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, reference().radiosity);
  std::vector<double> per_value = bound.per_value;
  for (double& b : per_value) b += reference_slack(reference(), kReflectance * q.max_row_sum);
  worst_error_over_bound(f.radiosity, reference().radiosity, per_value);

  const double top = *std::max_element(reference().radiosity.begin(), reference().radiosity.end());
  char note[200];
  std::snprintf(note, sizeof note,
                "%.1f%% of nonzero factors below 1 LSB, %llu zeroed (%.3g of the energy), max column energy error %.3g",
                100.0 * static_cast<double>(facts.below_one_lsb) / static_cast<double>(facts.nonzero),
                static_cast<unsigned long long>(q.zeroed_form_factors), q.zeroed_energy_fraction, q.max_column_energy_error);
  print_figures({name, max_relative_error(f.radiosity, reference().radiosity),
                 *std::max_element(per_value.begin(), per_value.end()) / top, &f, q.energy_error_fraction, note});
  if (bits == 8) {
    EXPECT_GT(facts.below_one_lsb, facts.nonzero / 10) << "the case is meant to put many factors below one LSB";
    EXPECT_GT(q.zeroed_form_factors, 0u);
    EXPECT_GT(q.zeroed_energy_fraction, 0.0);  // and the report says what they carried
  }
}

TEST(CoarseFormFactors, EightBitsOnTwoThousandPatchesStayWithinTheBoundTheBitsAllow) {
  EXPECT_LT(closure_error(room()), 1e-9);
  expect_bits_bound_holds(8);
}

TEST(CoarseFormFactors, SixteenBitsOnTheSameRoomForComparison) { expect_bits_bound_holds(16); }

}  // namespace
}  // namespace radbake::stability
