// Reflectance from 0 to 0.999 in a closed room: the cube [0, 4]³ cut into 4 × 4 unit cells a face
// (96 patches, Howell's exact factors), lit by the four central ceiling cells.
//
// Bounds. Converged cases: every value within testing::fixed_error_bound (quantisation, unshot
// and rounding parts, ∞-norm, derived in tests/support/fixed_error_bound.h) plus the reference's
// own residual bound (reference_solution.h). Every case: the closed-room energy identity
// (closed_room_balance.h) holds within H + ρ ε X. At ρ = 0.999 a shot limit stops the solve long
// before convergence: the stop reason must be the shot limit, and the unshot fraction reported
// must equal what the direct solve of the same quantised problem says is missing, within the
// bound missing_energy derives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "fixed/fixed_solve.h"
#include "stability/closed_room_balance.h"
#include "stability/rectangle_room.h"
#include "stability/reference_solution.h"
#include "stability/solve_checks.h"
#include "support/fixed_error_bound.h"

namespace radbake::stability {
namespace {

constexpr int kCells = 4;

RadiosityProblem lit_room(double reflectance) {
  const std::vector<AxisRectangle> patches = cube_cells(kCells);
  std::vector<double> emission(patches.size(), 0.0);
  for (int a : {1, 2})
    for (int b : {1, 2}) emission[cube_cell(kCells, 5, a, b)] = 1.0;  // the ceiling's centre
  return rectangle_problem(patches, reflectance, emission);
}

FixedSolveResult solve(const QuantisedScene& q, double tolerance, std::uint32_t max_shots) {
  FixedSolveOptions o;
  o.tolerance = tolerance;
  o.max_shots = max_shots;
  o.record_shooters = true;
  return solve_fixed(q, o);
}

// Every value within the derived bound; the energy identity; the figures.
void expect_within_bound(const std::string& name, const RadiosityProblem& p, const QuantisedScene& q, const FixedSolveResult& f) {
  expect_sane(q, f, name);
  const ReferenceSolution reference = reference_solution(p);
  const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, reference.radiosity);
  std::vector<double> per_value = bound.per_value;
  const double gamma_q = q.reflectance[0] / 65536.0 * q.max_row_sum;
  for (double& b : per_value) b += reference_slack(reference, gamma_q);
  worst_error_over_bound(f.radiosity, reference.radiosity, per_value);

  const ClosedRoomBalance balance = closed_room_balance(q, f);
  EXPECT_LE(balance.identity_gap, balance.identity_bound) << name;

  const double top = *std::max_element(reference.radiosity.begin(), reference.radiosity.end());
  print_figures({name, max_relative_error(f.radiosity, reference.radiosity),
                 *std::max_element(per_value.begin(), per_value.end()) / top, &f, q.energy_error_fraction,
                 "closed cube 96 patches, 16-bit factors"});
}

TEST(ReflectanceExtremes, ZeroReflectanceGivesBackTheEmissionInOneShotPerEmitter) {
  const RadiosityProblem p = lit_room(0.0);
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve(q, 0.0, 1000);
  EXPECT_EQ(f.report.stop, fw::StopReason::converged);
  EXPECT_EQ(f.report.shots, 4u);  // each emitter shoots once; nothing comes back
  EXPECT_EQ(f.radiosity_lsb, std::vector<std::uint32_t>(q.emission.begin(), q.emission.end()));
  EXPECT_EQ(f.report.residue_q16, 0);
  EXPECT_EQ(f.report.unshot_power, 0u);
  expect_within_bound("reflectance 0", p, q, f);
}

TEST(ReflectanceExtremes, HalfAndNinetyNinePercentConvergeWithinTheBound) {
  for (double rho : {0.5, 0.99}) {
    const RadiosityProblem p = lit_room(rho);
    const QuantisedScene q = quantise(p);
    const FixedSolveResult f = solve(q, 1e-6, 10'000'000);
    EXPECT_EQ(f.report.stop, fw::StopReason::converged) << rho;
    expect_within_bound("reflectance " + std::to_string(rho).substr(0, 4), p, q, f);
  }
}

TEST(ReflectanceExtremes, NinetyNinePointNineStopsAtTheShotLimitAndSaysHowMuchIsMissing) {
  const RadiosityProblem p = lit_room(0.999);
  EXPECT_LT(closure_error(p), 1e-12);  // the room is closed: the identity's premise
  const QuantisedScene q = quantise(p);
  const std::uint32_t limit = 2000;  // about 20 shots a patch: far from ρ^k → 0 at ρ = 0.999
  const FixedSolveResult f = solve(q, 1e-6, limit);
  ASSERT_EQ(f.report.stop, fw::StopReason::shot_limit);
  EXPECT_EQ(f.report.shots, limit);
  EXPECT_GT(f.unshot_fraction, 1e-6);  // the report does not claim convergence

  // The direct solve of the same quantised problem (the target's units) says what is missing.
  const RadiosityProblem target_units = dequantise(q);
  const ReferenceSolution exact = reference_solution(target_units);
  double exact_power = 0;
  for (int i = 0; i < q.patch_count; ++i) exact_power += q.area[i] * exact.radiosity[static_cast<std::size_t>(i)];
  const double area_total = std::accumulate(q.area.begin(), q.area.end(), 0.0);
  const ClosedRoomBalance balance = closed_room_balance(q, f);
  EXPECT_LE(balance.identity_gap, balance.identity_bound);
  const MissingEnergy missing = missing_energy(balance, exact_power, area_total * exact.error_bound);
  EXPECT_NEAR(missing.implied_unshot_fraction, f.unshot_fraction, missing.bound);
  EXPECT_LT(missing.bound, 1e-2 * f.unshot_fraction);  // a bound that pins the figure down

  // And the per-value bound still holds, its unshot part now carrying the weight.
  expect_within_bound("reflectance 0.999, shot limit " + std::to_string(limit), p, q, f);
  std::printf("[stability] detail reflectance 0.999 shot limit: unshot fraction %.6g, implied by the direct solve %.6g ± %.3g\n",
              f.unshot_fraction, missing.implied_unshot_fraction, missing.bound);
}

TEST(ReflectanceExtremes, NinetyNinePointNineConvergesGivenTheShots) {
  const RadiosityProblem p = lit_room(0.999);
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve(q, 1e-6, 20'000'000);
  EXPECT_EQ(f.report.stop, fw::StopReason::converged);
  expect_within_bound("reflectance 0.999", p, q, f);
}

}  // namespace
}  // namespace radbake::stability
