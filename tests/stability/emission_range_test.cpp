// Emission over six decades in the closed 96-patch cube room (ρ = 0.5): a dim emitter in a floor
// corner beside the bright ceiling centre. What resolution does the dim one get?
//
// The host maps the bound E_max / (1 − γ_q) to 2^30 LSB (γ_q = ρ^q · max quantised row sum ≈ ½),
// so the dim emitter holds E_dim · 2^30 (1 − γ_q) / E_max LSB, ½ LSB of rounding: at
// E_max / E_dim = 10^6 that is 2^29 / 10^6 ≈ 537 LSB, 10^-3 of itself.
//
// Its contribution is measured two ways, each against a derived bound:
//  - alone at the scene's scale (the quantised scene with the bright emitters set to 0):
//    testing::fixed_error_bound, whose parts in LSB are ½ / (1 − γ) for its emission, ½ for the
//    final carry and about γ / (1 − γ) for the ΔB errors that shooters pass on; a few LSB, so
//    the contribution is asserted to within 8 LSB of its 537 (1.5 %);
//  - inside the scene, as B_both − B_bright: the exact solutions of the quantised problems add
//    (same K_q, emission quantised patch by patch), B*_q,both = B*_q,bright + B*_q,dim, so
//    |B_both − B_bright − B*_dim| ≤ (unshot + rounding parts of both solves) + the quantisation
//    part of the dim problem (tests/support/fixed_error_bound.h names the parts).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fixed/fixed_solve.h"
#include "stability/rectangle_room.h"
#include "stability/reference_solution.h"
#include "stability/solve_checks.h"
#include "support/fixed_error_bound.h"

namespace radbake::stability {
namespace {

constexpr int kCells = 4;
constexpr double kReflectance = 0.5;
const std::size_t kDim = cube_cell(kCells, 4, 0, 0);  // a floor corner

RadiosityProblem room(double bright, double dim) {
  std::vector<double> emission(static_cast<std::size_t>(6 * kCells * kCells), 0.0);
  for (int a : {1, 2})
    for (int b : {1, 2}) emission[cube_cell(kCells, 5, a, b)] = bright;  // the ceiling's centre
  emission[kDim] = dim;
  return rectangle_problem(cube_cells(kCells), kReflectance, emission);
}

FixedSolveResult solve(const QuantisedScene& q) {
  FixedSolveOptions o;
  o.tolerance = 1e-12;  // to the last LSB: what is left is rounding, not unshot light
  o.max_shots = 10'000'000;
  o.record_shooters = true;
  return solve_fixed(q, o);
}

struct Solved {
  RadiosityProblem problem;
  QuantisedScene scene;
  FixedSolveResult fixed;
  ReferenceSolution reference;
  testing::ErrorBound bound;
};

Solved solved(RadiosityProblem p, QuantisedScene q, const std::string& name) {
  Solved s{std::move(p), std::move(q), {}, {}, {}};
  s.fixed = solve(s.scene);
  expect_sane(s.scene, s.fixed, name);
  EXPECT_EQ(s.fixed.report.stop, fw::StopReason::converged) << name;
  s.reference = reference_solution(s.problem);
  s.bound = testing::fixed_error_bound(s.problem, s.scene, s.fixed, s.reference.radiosity);
  return s;
}

double gamma_of(const QuantisedScene& q) { return q.reflectance[0] / 65536.0 * q.max_row_sum; }

// The whole analysis for a dim emitter of `dim` beside bright emitters of `bright`: its LSBs, the
// three solves (both, bright only, dim alone at the scene's scale) and both bounds above.
void expect_dim_emitter_resolved(const std::string& name, double bright, double dim) {
  const RadiosityProblem p_both = room(bright, dim);
  const QuantisedScene q_both = quantise(p_both);
  const double gamma = gamma_of(q_both);
  const double scale = q_both.radiosity_scale;
  // The resolution the 2^30 bound leaves the dim emitter.
  EXPECT_DOUBLE_EQ(scale, std::ldexp(1.0, 30) * (1 - gamma) / bright);
  const double dim_lsb = dim * scale;
  EXPECT_NEAR(q_both.emission[kDim], dim_lsb, 0.5) << name;

  const Solved both = solved(p_both, q_both, name);
  const double slack_both = reference_slack(both.reference, gamma);
  for (std::size_t k = 0; k < both.bound.per_value.size(); ++k)
    EXPECT_NEAR(both.fixed.radiosity[k], both.reference.radiosity[k], both.bound.per_value[k] + slack_both) << name << " " << k;

  const Solved lit = solved(room(bright, 0.0), quantise(room(bright, 0.0)), name + ", bright only");
  ASSERT_EQ(lit.scene.radiosity_scale, scale);  // the same LSB, so the solves can be subtracted
  QuantisedScene q_dim = q_both;                // the dim emitter alone, at the scene's scale
  for (std::size_t k = 0; k < q_dim.emission.size(); ++k)
    if (k != kDim) q_dim.emission[k] = 0;
  const Solved alone = solved(room(0.0, dim), q_dim, name + ", dim alone");

  // Alone: within the oracle, and the oracle within 8 LSB at the emitter itself.
  const double slack_dim = reference_slack(alone.reference, gamma);
  for (std::size_t k = 0; k < alone.bound.per_value.size(); ++k)
    EXPECT_NEAR(alone.fixed.radiosity[k], alone.reference.radiosity[k], alone.bound.per_value[k] + slack_dim) << name << " " << k;
  const double alone_bound_lsb = (alone.bound.per_value[kDim] + slack_dim) * scale;
  EXPECT_LE(alone_bound_lsb, 8.0) << name;

  // Inside the scene: the difference of the two solves.
  const double composed = both.bound.unshot + both.bound.rounding + lit.bound.unshot + lit.bound.rounding +
                          alone.bound.quantisation + slack_dim;
  double worst = 0;
  for (std::size_t k = 0; k < p_both.emission.size(); ++k) {
    const double difference = both.fixed.radiosity[k] - lit.fixed.radiosity[k];
    EXPECT_NEAR(difference, alone.reference.radiosity[k], composed) << name << " " << k;
    if (k == kDim) worst = std::abs(difference - alone.reference.radiosity[k]);
  }
  const double exact_dim = alone.reference.radiosity[kDim];
  print_figures({name + ", dim emitter alone", std::abs(alone.fixed.radiosity[kDim] - exact_dim) / exact_dim,
                 alone_bound_lsb / scale / exact_dim, &alone.fixed, q_dim.energy_error_fraction,
                 "dim emission " + std::to_string(q_both.emission[kDim]) + " LSB"});
  print_figures({name + ", dim inside the scene", worst / exact_dim, composed / exact_dim, &both.fixed,
                 q_both.energy_error_fraction, "B_both − B_bright at the dim emitter"});
}

TEST(EmissionRange, BrightestOverDimmestOfAMillionResolvesTheDimOneToAFewLsbOf537) {
  expect_dim_emitter_resolved("emission 10^6 : 1", 1e6, 1.0);
}

TEST(EmissionRange, AnEmitterAMillionTimesBelowTheTypicalRadiosityKeepsTheLsbsItIsGiven) {
  const RadiosityProblem lit = room(1.0, 0.0);
  std::vector<double> b = reference_solution(lit).radiosity;
  std::nth_element(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(b.size() / 2), b.end());
  const double typical = b[b.size() / 2];
  // E_dim = 10^-6 · typical, typical ≈ 0.047 (the median patch), so E_dim · 2^29 ≈ 25 LSB: the
  // same 8-LSB bound now allows a third of the dim emitter's own light; inside the scene the
  // bright solves' rounding (tens of LSB) exceeds it: below resolution there, and the bound says so.
  expect_dim_emitter_resolved("emission 10^-6 of typical radiosity", 1.0, 1e-6 * typical);
}

TEST(EmissionRange, AnEmitterBelowHalfAnLsbRoundsToZeroAndTheBoundCoversWhatItLoses) {
  const double dim = 0.25 / (std::ldexp(1.0, 30) * (1 - 0.5));  // about ¼ LSB at γ ≈ ½
  const RadiosityProblem p = room(1.0, dim);
  const QuantisedScene q = quantise(p);
  ASSERT_EQ(q.emission[kDim], 0u);  // below resolution: nothing of it reaches the target
  // ...and the quantiser says so: one emitter gone, with its share of the emitted power.
  EXPECT_EQ(q.zeroed_emitters, 1u);
  double emitted = 0;
  for (int i = 0; i < p.patch_count; ++i) emitted += p.area[static_cast<std::size_t>(i)] * p.E(i, 0);
  EXPECT_DOUBLE_EQ(q.zeroed_emission_fraction, p.area[kDim] * dim / emitted);
  const Solved s = solved(p, q, "emitter below ½ LSB");
  const double slack = reference_slack(s.reference, gamma_of(q));
  // The oracle's quantisation part holds |E_q − E| = dim, so the loss is inside the bound.
  EXPECT_GE(s.bound.quantisation, dim);
  for (std::size_t k = 0; k < s.bound.per_value.size(); ++k)
    EXPECT_NEAR(s.fixed.radiosity[k], s.reference.radiosity[k], s.bound.per_value[k] + slack) << k;
  print_figures({"emitter below ½ LSB",
                 std::abs(s.fixed.radiosity[kDim] - s.reference.radiosity[kDim]) / s.reference.radiosity[kDim],
                 (s.bound.per_value[kDim] + slack) / s.reference.radiosity[kDim], &s.fixed, q.energy_error_fraction,
                 "dim emission rounds to 0 LSB; reported as zeroed_emitters"});
}

}  // namespace
}  // namespace radbake::stability
