// The fixed-point core against double precision: on the same quantised inputs (the difference is
// rounding, bounded per shot), against the direct solve of the original problem (within the bound
// the bits give), and at the extremes.
#include <gtest/gtest.h>

#include <cmath>

#include "fixed/fixed_solve.h"
#include "reference/reference_solver.h"
#include "analytic/analytic_scenes.h"
#include "support/fixed_error_bound.h"

namespace radbake {
namespace {

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, top = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff = std::max(diff, std::abs(a[k] - b[k]));
    top = std::max(top, std::abs(b[k]));
  }
  return diff / top;
}

TEST(FixedVsReference, SameQuantisedInputsDifferOnlyByTheRoundingBound) {
  const RadiosityProblem p = asymmetric_scene(30, 3, 21);
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve_fixed(q, {1e-9, 1'000'000, true});
  ASSERT_EQ(f.report.stop, fw::StopReason::converged);
  const testing::Replay r = testing::replay_exact(q, f.shooters);
  double worst_bound = 0;
  for (std::size_t k = 0; k < r.radiosity.size(); ++k) {
    EXPECT_LE(std::abs(f.radiosity_lsb[k] - r.radiosity[k]), r.radiosity_bound[k]) << k;
    EXPECT_LE(std::abs(f.unshot_lsb[k] - r.unshot[k]), r.unshot_bound[k]) << k;
    worst_bound = std::max(worst_bound, r.radiosity_bound[k]);
  }
  // Half an LSB per update, damped by ρF on the way: the bound stays a few LSB per shot at most.
  EXPECT_LT(worst_bound, 0.5 * static_cast<double>(f.report.shots) + 1);
}

TEST(FixedVsReference, TheDifferenceShrinksAsRadiosityBitsAreAdded) {
  const RadiosityProblem p = asymmetric_scene(20, 1, 4);
  double previous = 1.0;
  for (int bits : {10, 14, 18, 22, 26, 30}) {
    const QuantisedScene q = quantise(p, {16, bits});
    const FixedSolveResult f = solve_fixed(q, {1e-9, 1'000'000, true});
    const testing::Replay r = testing::replay_exact(q, f.shooters);
    std::vector<double> fixed_lsb(f.radiosity_lsb.begin(), f.radiosity_lsb.end());
    const double difference = max_relative_difference(fixed_lsb, r.radiosity);
    // Each 4 bits make an LSB 16 times finer; the rounding bound in LSB grows only with the number
    // of shots, so the relative difference must fall by more than 4 every step.
    EXPECT_LT(difference, previous / 4) << "bits " << bits;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-7);
}

TEST(FixedVsReference, AllSolversAgreeWithTheDirectSolveWithinTheirTolerances) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const RadiosityProblem p = asymmetric_scene(8, 3, seed);
    const ReferenceResult direct = make_reference_solver("direct")->solve(p, {});
    // Iterative double solvers: error ≤ ||K⁻¹||·||r|| ≤ √(3n) · tol · ||E||₂ / (1 − γ) in the ∞-norm.
    double gamma = 0, e_norm = 0;
    for (int i = 0; i < p.patch_count; ++i) {
      double row = 0;
      for (int j = 0; j < p.patch_count; ++j) row += p.F(i, j);
      for (int c = 0; c < p.channel_count; ++c) gamma = std::max(gamma, p.rho(i, c) * row);
    }
    for (double e : p.emission) e_norm += e * e;
    const double tol = 1e-10;
    const double iterative_bound = std::sqrt(3.0 * p.patch_count) * tol * std::sqrt(e_norm) / (1 - gamma);
    for (const char* name : {"jacobi", "gauss-seidel", "southwell"}) {
      ReferenceOptions o;
      o.tolerance = tol;
      const ReferenceResult r = make_reference_solver(name)->solve(p, o);
      ASSERT_TRUE(r.converged) << name;
      for (std::size_t k = 0; k < r.radiosity.size(); ++k)
        EXPECT_NEAR(r.radiosity[k], direct.radiosity[k], iterative_bound) << name << " seed " << seed << " " << k;
    }
    const QuantisedScene q = quantise(p);
    const FixedSolveResult f = solve_fixed(q, {1e-7, 1'000'000, true});
    const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, direct.radiosity);
    for (std::size_t k = 0; k < direct.radiosity.size(); ++k)
      EXPECT_NEAR(f.radiosity[k], direct.radiosity[k], bound.per_value[k]) << "fixed seed " << seed << " " << k;
    EXPECT_LT(bound.per_value[0], 1e-3 * direct.radiosity[0]);  // a bound worth having
  }
}

TEST(FixedVsReference, FewerFormFactorBitsCostAccuracyAndTheBoundSaysHowMuch) {
  const RadiosityProblem p = asymmetric_scene(16, 1, 8);
  const ReferenceResult direct = make_reference_solver("direct")->solve(p, {});
  double previous_error = 0;
  for (int bits : {16, 12, 8}) {
    const QuantisedScene q = quantise(p, {bits, 30});
    const FixedSolveResult f = solve_fixed(q, {1e-9, 1'000'000, true});
    const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, direct.radiosity);
    for (std::size_t k = 0; k < direct.radiosity.size(); ++k)
      EXPECT_NEAR(f.radiosity[k], direct.radiosity[k], bound.per_value[k]) << "bits " << bits;
    const double error = max_relative_difference(f.radiosity, direct.radiosity);
    EXPECT_GT(error, previous_error) << "bits " << bits;
    previous_error = error;
  }
}

TEST(FixedVsReference, EmissionDynamicRangeOfAMillion) {
  RadiosityProblem p = asymmetric_scene(12, 1, 13);
  p.emission.assign(12, 0.0);
  p.emission[0] = 1e6;
  p.emission[11] = 1.0;  // 10^6 below the brightest, and alone in its corner of the scene
  const ReferenceResult direct = make_reference_solver("direct")->solve(p, {});
  const QuantisedScene q = quantise(p);
  EXPECT_GE(q.emission[11], 64u);  // the dim emitter keeps six bits or more at the 30-bit bound
  const FixedSolveResult f = solve_fixed(q, {1e-10, 1'000'000, true});
  EXPECT_EQ(f.report.saturations, 0u);
  const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, direct.radiosity);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_NEAR(f.radiosity[k], direct.radiosity[k], bound.per_value[k]) << k;
  // The dim emitter's own radiosity is still resolved to better than 2% of itself.
  EXPECT_NEAR(f.radiosity[11], direct.radiosity[11], 0.02 * direct.radiosity[11]);
}

TEST(FixedVsReference, AllReflectancesZeroGiveBackTheEmission) {
  RadiosityProblem p = asymmetric_scene(9, 3, 17);
  p.reflectance.assign(p.reflectance.size(), 0.0);
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve_fixed(q, {0.0, 1000, false});
  EXPECT_EQ(f.report.stop, fw::StopReason::converged);
  for (std::size_t k = 0; k < p.emission.size(); ++k) EXPECT_EQ(f.radiosity_lsb[k], q.emission[k]) << k;
  EXPECT_EQ(f.report.residue_q16, 0);
}

TEST(FixedVsReference, ZeroEmissionAndASinglePatch) {
  RadiosityProblem dark = asymmetric_scene(5, 1, 2);
  dark.emission.assign(5, 0.0);
  const FixedSolveResult f = solve_fixed(quantise(dark), {0.0, 1000, false});
  EXPECT_EQ(f.report.shots, 0u);
  EXPECT_EQ(f.unshot_fraction, 0.0);
  for (double b : f.radiosity) EXPECT_EQ(b, 0.0);

  const RadiosityProblem one = sphere_enclosure({2.0}, 1, {0.5}, {1.0});  // sees only itself
  const QuantisedScene q = quantise(one);
  const FixedSolveResult s = solve_fixed(q, {1e-9, 1000, false});
  EXPECT_NEAR(s.radiosity[0], 2.0, 2.0 * 1e-6);  // B = E / (1 − ρ)
}

}  // namespace
}  // namespace radbake
