// The double-precision reference solvers against scenes with exact answers, against each other,
// and against the contract in reference_solver.h (stopping rule, history, observer, refusals).
#include "reference/reference_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "problem/radiosity_problem.h"
#include "analytic/analytic_scenes.h"

namespace radbake {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTolerance = 1e-10;            // tight enough that the bounds below are tested, far above ε
constexpr double kOppositeFaces = 0.199824896;  // Howell, as in cube_room
constexpr double kAdjacentFaces = 0.200043776;

// ---------------------------------------------------------------------------------------------
// Helpers, written independently of host/reference so that they can judge it.

ReferenceOptions tight_options() {
  ReferenceOptions options;
  options.tolerance = kTolerance;
  return options;
}

ReferenceResult solve_with(std::string_view method, const RadiosityProblem& p, const ReferenceOptions& options) {
  return make_reference_solver(method)->solve(p, options);
}

bool is_iterative(std::string_view method) { return method != "direct"; }

std::int64_t row_ops_per_step(std::string_view method, const RadiosityProblem& p) {
  return method == "southwell" ? 1 : p.patch_count;
}

std::size_t at(const RadiosityProblem& p, int patch, int channel) {
  return static_cast<std::size_t>(patch) * static_cast<std::size_t>(p.channel_count) + static_cast<std::size_t>(channel);
}

double max_abs(std::span<const double> v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_abs_difference(std::span<const double> a, std::span<const double> b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

double emission_norm(const RadiosityProblem& p) {
  double s = 0;
  for (double e : p.emission) s += e * e;
  return std::sqrt(s);
}

// q = max over patches and channels of ρ_ic Σ_j F_ij = ||diag(ρ_c) F||_∞. Then
// ||K_c⁻¹||_∞ = ||Σ_k (diag(ρ_c)F)^k||_∞ ≤ 1/(1 − q).
double contraction(const RadiosityProblem& p) {
  double q = 0;
  for (int i = 0; i < p.patch_count; ++i) {
    double row = 0;
    for (int j = 0; j < p.patch_count; ++j) row += p.F(i, j);
    for (int c = 0; c < p.channel_count; ++c) q = std::max(q, p.rho(i, c) * row);
  }
  return q;
}

// ||E − K x||₂ / ||E||₂, channel by channel, as plainly as possible.
double true_relative_residual(const RadiosityProblem& p, std::span<const double> x) {
  double s = 0;
  for (int c = 0; c < p.channel_count; ++c)
    for (int i = 0; i < p.patch_count; ++i) {
      double irradiance = 0;
      for (int j = 0; j < p.patch_count; ++j) irradiance += p.F(i, j) * x[at(p, j, c)];
      const double r = p.E(i, c) - x[at(p, i, c)] + p.rho(i, c) * irradiance;
      s += r * r;
    }
  return std::sqrt(s) / emission_norm(p);
}

// How far a method's answer may be from the exact solution x*, in the ∞-norm.
// * Residual part: K(x* − x) = r with ||r||_∞ ≤ ||r||₂ = h·||E||₂ (h the last recorded relative
//   residual), so ||x − x*||_∞ ≤ h·||E||₂ / (1 − q). Southwell records the residual ΔB of its shot
//   radiosity S; its answer B = S + ΔB is off by K⁻¹ diag(ρ)F ΔB, at most q/(1 − q)·||ΔB||_∞:
//   the same bound covers it.
// * Rounding part: a computed residual differs from the true one by ≤ (n + 3)ε||x||_∞ per entry (an
//   n-term sum with weights adding to ≤ 1, then E, ρ and the subtraction); the sphere's exact
//   formula loses about nε/(1 − ρ̄) relative in its division; Southwell adds one rounded increment
//   per shot to B and to ΔB, which drifts B − ΔB from S by ≤ ε||B||_∞ per shot. Each of these is
//   amplified by at most 1/(1 − q); 4(n + 3 + shots)ε||x*||_∞/(1 − q) covers them with room to spare.
double error_bound(const RadiosityProblem& p, std::string_view method, const ReferenceResult& result, double solution_scale) {
  const double amplification = 1.0 / (1.0 - contraction(p));
  const double shots = method == "southwell" ? static_cast<double>(result.row_ops) : 0.0;
  const double residual_part = result.history.back().relative_residual * emission_norm(p) * amplification;
  const double rounding_part = 4.0 * (p.patch_count + 3 + shots) * kEps * solution_scale * amplification;
  return residual_part + rounding_part;
}

// A sphere with unequal areas (0.5 .. 3.0), two channels: channel 0 has ρ everywhere, channel 1
// between 0.4ρ and ρ; every third patch emits, unequally.
RadiosityProblem test_sphere(int n, double rho) {
  std::vector<double> area(static_cast<std::size_t>(n));
  std::vector<double> reflectance(static_cast<std::size_t>(n) * 2);
  std::vector<double> emission(static_cast<std::size_t>(n) * 2, 0.0);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    area[k] = 0.5 + 0.25 * ((7 * i) % 11);
    reflectance[2 * k] = rho;
    reflectance[2 * k + 1] = rho * (0.4 + 0.1 * ((5 * i) % 7));
    if (i % 3 == 0) {
      emission[2 * k] = 1.0 + i % 4;
      emission[2 * k + 1] = 0.5;
    }
  }
  return sphere_enclosure(std::move(area), 2, std::move(reflectance), std::move(emission));
}

// A cube with a different reflectance on every face and channel (0.3 .. 0.8) and two emitters.
RadiosityProblem test_cube() {
  std::vector<double> reflectance(18), emission(18, 0.0);
  for (std::size_t k = 0; k < 18; ++k) reflectance[k] = 0.3 + 0.5 * static_cast<double>((7 * k) % 18) / 17.0;
  auto rgb = [](std::size_t face, std::size_t c) { return face * 3 + c; };
  emission[rgb(5, 0)] = 4.0;  // a warm ceiling light
  emission[rgb(5, 1)] = 3.0;
  emission[rgb(5, 2)] = 2.0;
  emission[rgb(0, 2)] = 1.0;  // a blue wall
  return cube_room(3, std::move(reflectance), std::move(emission));
}

// Cube with the floor (face 4) emitting 1 and reflectance ρ everywhere: by symmetry the four
// walls share one radiosity, leaving floor, ceiling and wall. Each wall sees floor, ceiling and
// two walls edge-on and one wall opposite. Solved by Cramer's rule, independently of Eigen.
struct FloorLitCube {
  double floor, ceiling, wall;
};

FloorLitCube floor_lit_cube_exact(double rho) {
  const double o = rho * kOppositeFaces, a = rho * kAdjacentFaces;
  const double m[3][3] = {{1, -o, -4 * a}, {-o, 1, -4 * a}, {-a, -a, 1 - o - 2 * a}};
  const double rhs[3] = {1, 0, 0};
  auto det = [](const double(&k)[3][3]) {
    return k[0][0] * (k[1][1] * k[2][2] - k[1][2] * k[2][1]) - k[0][1] * (k[1][0] * k[2][2] - k[1][2] * k[2][0]) +
           k[0][2] * (k[1][0] * k[2][1] - k[1][1] * k[2][0]);
  };
  double x[3];
  for (int col = 0; col < 3; ++col) {
    double k[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) k[r][c] = c == col ? rhs[r] : m[r][c];
    x[col] = det(k) / det(m);
  }
  return {x[0], x[1], x[2]};
}

// Unshot power Σ_j A_j ΔB_jc per channel, from B alone, in a closed reciprocal scene with every
// ρ > 0: Southwell keeps B = E + diag(ρ)F S, so Σ_j A_j (B_j − E_j)/ρ_j = Σ_k S_k Σ_j A_j F_jk =
// Σ_k A_k S_k (reciprocity, then rows summing to 1), and ΔB = B − S gives
// U_c = Σ_j A_j (B_jc − (B_jc − E_jc)/ρ_jc).
std::vector<double> unshot_power_from_radiosity(const RadiosityProblem& p, std::span<const double> b) {
  std::vector<double> power(static_cast<std::size_t>(p.channel_count), 0.0);
  for (int j = 0; j < p.patch_count; ++j)
    for (int c = 0; c < p.channel_count; ++c) {
      const double bj = b[at(p, j, c)];
      power[static_cast<std::size_t>(c)] += p.area[static_cast<std::size_t>(j)] * (bj - (bj - p.E(j, c)) / p.rho(j, c));
    }
  return power;
}

std::string param_name(const testing::TestParamInfo<std::string_view>& info) {
  std::string s(info.param);
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

// ---------------------------------------------------------------------------------------------
// Names and refusals.

TEST(ReferenceSolverNames, AreTheFourMethodsInOrderAndEachBuildsItself) {
  const auto names = reference_solver_names();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "jacobi");
  EXPECT_EQ(names[1], "gauss-seidel");
  EXPECT_EQ(names[2], "southwell");
  EXPECT_EQ(names[3], "direct");
  for (std::string_view name : names) EXPECT_EQ(make_reference_solver(name)->name(), name);
}

TEST(ReferenceSolverNames, UnknownNameThrowsNamingIt) {
  for (std::string_view bad : {"sor", "", "Jacobi", "gauss_seidel", "direct "}) {
    try {
      (void)make_reference_solver(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      std::string quoted(1, '"');  // built by appending: GCC 12's -Wrestrict misfires on "\"" + s + "\""
      quoted.append(bad).push_back('"');
      EXPECT_NE(std::string(e.what()).find(quoted), std::string::npos) << e.what();
    }
  }
}

TEST(DirectSolver, RefusesMoreThan4096Patches) {
  RadiosityProblem p;  // valid (all F = 0), just too large: 4097² doubles
  p.patch_count = 4097;
  p.form_factors.assign(static_cast<std::size_t>(4097) * 4097, 0.0);
  p.area.assign(4097, 1.0);
  p.reflectance.assign(4097, 0.5);
  p.emission.assign(4097, 1.0);
  try {
    (void)solve_with("direct", p, {});
    ADD_FAILURE() << "solved 4097 patches directly";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4096"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// What every method must do.

class EveryMethod : public testing::TestWithParam<std::string_view> {};
INSTANTIATE_TEST_SUITE_P(Reference, EveryMethod, testing::ValuesIn(reference_solver_names()), param_name);

TEST_P(EveryMethod, ReflectanceOfOneIsRefusedNamingReflectance) {
  RadiosityProblem p = test_sphere(4, 0.5);
  p.reflectance[3] = 1.0;  // sphere_enclosure validated the original; break it afterwards
  try {
    (void)solve_with(GetParam(), p, {});
    ADD_FAILURE() << "accepted ρ = 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reflectance"), std::string::npos) << e.what();
  }
}

TEST_P(EveryMethod, MeaninglessOptionsAreRefused) {
  const RadiosityProblem p = test_sphere(4, 0.5);
  ReferenceOptions nan_tolerance;
  nan_tolerance.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)solve_with(GetParam(), p, nan_tolerance), std::invalid_argument);
  ReferenceOptions negative_budget;
  negative_budget.max_row_ops = -1;
  EXPECT_THROW((void)solve_with(GetParam(), p, negative_budget), std::invalid_argument);
}

TEST_P(EveryMethod, NoEmissionGivesZeroRadiosityWithoutWork) {
  const RadiosityProblem p = sphere_enclosure({1.0, 2.0, 3.0}, 3, std::vector<double>(9, 0.9), std::vector<double>(9, 0.0));
  int observed = 0;
  ReferenceOptions options;
  options.observer = [&](std::int64_t, std::span<const double>) { ++observed; };
  const ReferenceResult r = solve_with(GetParam(), p, options);
  EXPECT_EQ(r.radiosity, std::vector<double>(9, 0.0));
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.row_ops, 0);
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_EQ(r.history[0].row_ops, 0);
  EXPECT_EQ(r.history[0].relative_residual, 0.0);
  EXPECT_EQ(observed, 0);
}

TEST_P(EveryMethod, SphereEnclosureMatchesExactSolution) {
  const std::string_view method = GetParam();
  for (int n : {1, 7, 64})
    for (double rho : {0.0, 0.5, 0.9, 0.99}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", rho = " + std::to_string(rho));
      const RadiosityProblem p = test_sphere(n, rho);
      const std::vector<double> exact = sphere_enclosure_exact(p);
      const ReferenceResult r = solve_with(method, p, tight_options());
      ASSERT_TRUE(r.converged);
      if (is_iterative(method)) {
        EXPECT_LE(r.history.back().relative_residual, kTolerance);
      }
      EXPECT_LE(max_abs_difference(r.radiosity, exact), error_bound(p, method, r, max_abs(exact)));
    }
}

TEST_P(EveryMethod, CubeWithUniformEmissionGivesEOverOneMinusRho) {
  // Every row of the cube sums to 1, so B = E + ρB on every face: B = E/(1 − ρ) per channel.
  const double rho[3] = {0.3, 0.6, 0.9}, e[3] = {1.0, 2.0, 0.5};
  std::vector<double> reflectance, emission, exact;
  for (int face = 0; face < 6; ++face)
    for (int c = 0; c < 3; ++c) {
      reflectance.push_back(rho[c]);
      emission.push_back(e[c]);
      exact.push_back(e[c] / (1.0 - rho[c]));
    }
  const RadiosityProblem p = cube_room(3, reflectance, emission);
  const ReferenceResult r = solve_with(GetParam(), p, tight_options());
  ASSERT_TRUE(r.converged);
  EXPECT_LE(max_abs_difference(r.radiosity, exact), error_bound(p, GetParam(), r, max_abs(exact)));
}

TEST_P(EveryMethod, CubeLitFromTheFloorMatchesTheSymmetryReducedSystem) {
  for (double rho : {0.5, 0.9}) {
    SCOPED_TRACE("rho = " + std::to_string(rho));
    std::vector<double> emission(6, 0.0);
    emission[4] = 1.0;
    const RadiosityProblem p = cube_room(1, std::vector<double>(6, rho), emission);
    const FloorLitCube x = floor_lit_cube_exact(rho);
    const std::vector<double> exact = {x.wall, x.wall, x.wall, x.wall, x.floor, x.ceiling};
    const ReferenceResult r = solve_with(GetParam(), p, tight_options());
    ASSERT_TRUE(r.converged);
    EXPECT_LE(max_abs_difference(r.radiosity, exact), error_bound(p, GetParam(), r, max_abs(exact)));
    // Sanity of the reduction itself: in a closed room Σ A B = Σ A E / (1 − ρ) (ρ uniform).
    EXPECT_NEAR(4 * x.wall + x.floor + x.ceiling, 1.0 / (1.0 - rho), 1e-12);
  }
}

TEST_P(EveryMethod, CubeAbsorbsWhatItEmits) {
  // Closed and reciprocal: Σ_i A_i H_i = Σ_j A_j B_j for the irradiance H = F B, so
  // Σ A E = Σ A (1 − ρ) H channel by channel. With |H − H*| ≤ ||B − B*||_∞ (rows sum to 1),
  // the imbalance is at most Σ A · error_bound.
  const RadiosityProblem p = test_cube();
  const ReferenceResult r = solve_with(GetParam(), p, tight_options());
  ASSERT_TRUE(r.converged);
  const double bound = 6.0 * error_bound(p, GetParam(), r, max_abs(r.radiosity));
  for (int c = 0; c < 3; ++c) {
    double emitted = 0, absorbed = 0;
    for (int i = 0; i < 6; ++i) {
      double irradiance = 0;
      for (int j = 0; j < 6; ++j) irradiance += p.F(i, j) * r.radiosity[at(p, j, c)];
      emitted += p.area[static_cast<std::size_t>(i)] * p.E(i, c);
      absorbed += p.area[static_cast<std::size_t>(i)] * (1.0 - p.rho(i, c)) * irradiance;
    }
    EXPECT_NEAR(absorbed, emitted, bound) << "channel " << c;
  }
}

TEST_P(EveryMethod, AsymmetricScenesAgreeWithDirect) {
  // Both answers are within their own error_bound of the exact solution, so within the sum of
  // each other. For direct itself this compares with itself; its residual must then be at
  // rounding level: partial-pivot LU is backward stable and K (||K||_∞ ≤ 2, diagonally dominant)
  // has pivot growth ≤ 2, so ||E − Kx|| ≈ c·nε·||x|| ≤ c·nε·||E||/(1 − q) ≪ 1e-12 for n ≤ 8.
  for (int n : {6, 7, 8})
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed = " + std::to_string(seed));
      const RadiosityProblem p = asymmetric_scene(n, 3, seed);
      const ReferenceResult direct = solve_with("direct", p, tight_options());
      const ReferenceResult r = solve_with(GetParam(), p, tight_options());
      ASSERT_TRUE(r.converged);
      EXPECT_LE(direct.history.back().relative_residual, 1e-12);
      const double scale = max_abs(direct.radiosity);
      EXPECT_LE(max_abs_difference(r.radiosity, direct.radiosity),
                error_bound(p, GetParam(), r, scale) + error_bound(p, "direct", direct, scale));
    }
}

TEST_P(EveryMethod, StopsAtTheFirstSampleWithinTolerance) {
  const std::string_view method = GetParam();
  const RadiosityProblem p = asymmetric_scene(7, 3, 11);
  const ReferenceResult r = solve_with(method, p, tight_options());
  ASSERT_TRUE(r.converged);
  ASSERT_FALSE(r.history.empty());
  EXPECT_LE(r.history.back().relative_residual, kTolerance);
  EXPECT_EQ(r.history.back().row_ops, r.row_ops);
  if (!is_iterative(method)) {
    // Direct: one sample, counted as n row operations.
    EXPECT_EQ(r.history.size(), 1u);
    EXPECT_EQ(r.row_ops, p.patch_count);
    return;
  }
  const std::int64_t per_step = row_ops_per_step(method, p);
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    EXPECT_EQ(r.history[k].row_ops, static_cast<std::int64_t>(k) * per_step);
    if (k + 1 < r.history.size()) {
      EXPECT_GT(r.history[k].relative_residual, kTolerance) << "sample " << k;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// What the iterative methods must do.

class IterativeMethod : public testing::TestWithParam<std::string_view> {};
INSTANTIATE_TEST_SUITE_P(Reference, IterativeMethod, testing::Values("jacobi", "gauss-seidel", "southwell"), param_name);

TEST_P(IterativeMethod, ObserverSeesEveryStepWithItsRowOps) {
  const std::string_view method = GetParam();
  const RadiosityProblem p = asymmetric_scene(6, 2, 5);
  std::vector<std::int64_t> seen_row_ops;
  std::vector<double> last_seen;
  ReferenceOptions options = tight_options();
  options.observer = [&](std::int64_t row_ops, std::span<const double> b) {
    seen_row_ops.push_back(row_ops);
    last_seen.assign(b.begin(), b.end());
  };
  const ReferenceResult r = solve_with(method, p, options);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(seen_row_ops.size() + 1, r.history.size());  // every sample but the one at 0
  const std::int64_t per_step = row_ops_per_step(method, p);
  for (std::size_t k = 0; k < seen_row_ops.size(); ++k) {
    EXPECT_EQ(seen_row_ops[k], static_cast<std::int64_t>(k + 1) * per_step);
    EXPECT_EQ(seen_row_ops[k], r.history[k + 1].row_ops);
  }
  EXPECT_EQ(seen_row_ops.back(), r.row_ops);
  EXPECT_EQ(last_seen, r.radiosity);
}

TEST_P(IterativeMethod, MaxRowOpsIsNeverExceeded) {
  const std::string_view method = GetParam();
  const RadiosityProblem p = test_sphere(7, 0.9);
  const std::int64_t per_step = row_ops_per_step(method, p);
  ReferenceOptions options = tight_options();
  options.max_row_ops = 3 * per_step + (per_step - 1);  // room for 3 steps, not for a 4th
  const ReferenceResult r = solve_with(method, p, options);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.row_ops, 3 * per_step);
  EXPECT_EQ(r.history.size(), 4u);
  EXPECT_GT(r.history.back().relative_residual, kTolerance);

  options.max_row_ops = 0;  // not even one step: B stays E
  const ReferenceResult none = solve_with(method, p, options);
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.row_ops, 0);
  EXPECT_EQ(none.history.size(), 1u);
  EXPECT_EQ(none.radiosity, p.emission);
}

TEST_P(IterativeMethod, IteratesRiseMonotonicallyToTheSolution) {
  // With E ≥ 0 and diag(ρ)F ≥ 0 every method only ever adds non-negative amounts, starting from
  // E ≤ x*: B_k never falls and never passes x*. Jacobi: B_{k+1} − B_k = ρF(B_k − B_{k−1}) ≥ 0;
  // Gauss–Seidel likewise row by row; Southwell adds ρ_j F_ji ΔB_i ≥ 0. Rounding may blur this
  // by about (n + 3)ε|B| per entry, so 4(n + 3)ε||x*||_∞ is allowed.
  const RadiosityProblem p = asymmetric_scene(8, 3, 3);
  const std::vector<double> exact = solve_with("direct", p, {}).radiosity;
  const double slack = 4.0 * (p.patch_count + 3) * kEps * max_abs(exact) / (1.0 - contraction(p));
  std::vector<double> previous = p.emission;
  int violations = 0;
  ReferenceOptions options = tight_options();
  options.observer = [&](std::int64_t, std::span<const double> b) {
    for (std::size_t k = 0; k < b.size(); ++k)
      if (b[k] < previous[k] - slack || b[k] > exact[k] + slack) ++violations;
    previous.assign(b.begin(), b.end());
  };
  ASSERT_TRUE(solve_with(GetParam(), p, options).converged);
  EXPECT_EQ(violations, 0);
}

TEST_P(IterativeMethod, DivergentProblemStopsInsteadOfSpinning) {
  // validate() does not bound row sums: F = all ones (row sums 3) with ρ = 0.9 makes ρF grow
  // every iterate by up to 2.7×, until it overflows (after ~1,000 steps). The method must stop
  // there, unconverged, rather than run on to max_row_ops.
  const RadiosityProblem p = [] {
    RadiosityProblem q;
    q.patch_count = 3;
    q.form_factors.assign(9, 1.0);
    q.area.assign(3, 1.0);
    q.reflectance.assign(3, 0.9);
    q.emission.assign(3, 1.0);
    return q;
  }();
  ReferenceOptions options;
  options.max_row_ops = 1'000'000;  // a failure of the test, not a hang, if the method spins
  const ReferenceResult r = solve_with(GetParam(), p, options);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(std::isfinite(r.history.back().relative_residual));
  EXPECT_LT(r.row_ops, 100'000);
}

// Jacobi and Gauss–Seidel record the residual of the very B they hand to the observer.
TEST(SweepMethods, HistoryIsTheResidualOfTheObservedIterate) {
  // Independently computed, the two residuals differ by rounding only: ≤ (n + 3)ε||x||_∞ per entry,
  // √(nC) entries, over ||E||₂; ||x||_∞ ≤ ||E||_∞/(1 − q) ≤ 7||E||₂ here, so 1e-13 is ample.
  const RadiosityProblem p = asymmetric_scene(7, 3, 8);
  for (std::string_view method : {"jacobi", "gauss-seidel"}) {
    SCOPED_TRACE(std::string(method));
    std::vector<double> independent = {true_relative_residual(p, p.emission)};
    ReferenceOptions options = tight_options();
    options.observer = [&](std::int64_t, std::span<const double> b) { independent.push_back(true_relative_residual(p, b)); };
    const ReferenceResult r = solve_with(method, p, options);
    ASSERT_EQ(independent.size(), r.history.size());
    for (std::size_t k = 0; k < independent.size(); ++k) EXPECT_NEAR(r.history[k].relative_residual, independent[k], 1e-13);
  }
}

TEST(SweepMethods, GaussSeidelNeedsNoMoreSweepsThanJacobi) {
  std::vector<RadiosityProblem> scenes = {test_sphere(7, 0.5), test_sphere(7, 0.9), test_sphere(64, 0.99), test_cube()};
  for (int n : {6, 7, 8}) scenes.push_back(asymmetric_scene(n, 3, static_cast<std::uint32_t>(n)));
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    SCOPED_TRACE("scene " + std::to_string(s));
    const ReferenceResult jacobi = solve_with("jacobi", scenes[s], tight_options());
    const ReferenceResult gauss_seidel = solve_with("gauss-seidel", scenes[s], tight_options());
    ASSERT_TRUE(jacobi.converged);
    ASSERT_TRUE(gauss_seidel.converged);
    EXPECT_LE(gauss_seidel.row_ops, jacobi.row_ops);
  }
}

TEST(DirectSolver, RecordsTheTrueResidualOfItsAnswer) {
  const RadiosityProblem p = asymmetric_scene(8, 3, 4);
  const ReferenceResult r = solve_with("direct", p, {});
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_NEAR(r.history[0].relative_residual, true_relative_residual(p, r.radiosity), 1e-13);  // as above
}

// ---------------------------------------------------------------------------------------------
// Southwell specifics.

TEST(SouthwellSolver, ShooterSeesItselfThroughItsSelfFormFactor) {
  // One sphere patch: F_00 = 1. Each shot hands ρ·ΔB back to the shooter as unshot, so with
  // ρ = 1/2 and E = 1 the shots give B = 1.5, 1.75, ... and ||ΔB|| = 1/2, 1/4, ... exactly.
  const RadiosityProblem p = sphere_enclosure({2.0}, 1, {0.5}, {1.0});
  std::vector<double> seen;
  ReferenceOptions options;
  options.max_row_ops = 2;
  options.observer = [&](std::int64_t, std::span<const double> b) { seen.push_back(b[0]); };
  const ReferenceResult r = solve_with("southwell", p, options);
  EXPECT_EQ(seen, (std::vector<double>{1.5, 1.75}));
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_EQ(r.history[0].relative_residual, 1.0);  // S = 0: the residual is E itself
  EXPECT_EQ(r.history[1].relative_residual, 0.5);
  EXPECT_EQ(r.history[2].relative_residual, 0.25);
}

TEST(SouthwellSolver, ShootsTheLargestUnshotPowerLowestIndexOnTies) {
  // Cube faces 1 and 3 emit equally: a tie, so face 1 shoots first; face 3 then holds the most
  // unshot power (1 + ρF_31) and shoots second. Each shot is one multiply-add per receiver.
  const double rho = 0.5;
  std::vector<double> emission(6, 0.0);
  emission[1] = emission[3] = 1.0;
  const RadiosityProblem p = cube_room(1, std::vector<double>(6, rho), emission);
  std::vector<std::vector<double>> seen;
  ReferenceOptions options;
  options.max_row_ops = 2;
  options.observer = [&](std::int64_t, std::span<const double> b) { seen.emplace_back(b.begin(), b.end()); };
  (void)solve_with("southwell", p, options);
  ASSERT_EQ(seen.size(), 2u);
  const double second_shot = 1.0 + rho * p.F(3, 1);
  for (int j = 0; j < 6; ++j) {
    const double after_first = p.E(j, 0) + rho * p.F(j, 1) * 1.0;
    EXPECT_DOUBLE_EQ(seen[0][static_cast<std::size_t>(j)], after_first) << "face " << j;
    EXPECT_DOUBLE_EQ(seen[1][static_cast<std::size_t>(j)], after_first + rho * p.F(j, 3) * second_shot) << "face " << j;
  }
}

TEST(SouthwellSolver, ShootsAColumnOfFNotARow) {
  // Receiver j takes ρ_j F_ji ΔB_i. With unequal areas F_ji ≠ F_ij, so the first shot tells
  // the two apart. The shooter is the patch with the largest Σ_c E_ic·A_i.
  const RadiosityProblem p = asymmetric_scene(7, 3, 21);
  int shooter = 0;
  double best = 0;
  for (int i = 0; i < p.patch_count; ++i) {
    double power = 0;
    for (int c = 0; c < 3; ++c) power += p.E(i, c) * p.area[static_cast<std::size_t>(i)];
    if (power > best) best = power, shooter = i;
  }
  double largest_asymmetry = 0;
  for (int j = 0; j < p.patch_count; ++j)
    largest_asymmetry = std::max(largest_asymmetry, std::abs(p.F(j, shooter) - p.F(shooter, j)));
  ASSERT_GT(largest_asymmetry, 0.01) << "the scene cannot tell rows from columns";

  std::vector<double> first;
  ReferenceOptions options;
  options.max_row_ops = 1;
  options.observer = [&](std::int64_t, std::span<const double> b) { first.assign(b.begin(), b.end()); };
  (void)solve_with("southwell", p, options);
  ASSERT_EQ(first.size(), p.emission.size());
  for (int j = 0; j < p.patch_count; ++j)
    for (int c = 0; c < 3; ++c)
      EXPECT_DOUBLE_EQ(first[at(p, j, c)], p.E(j, c) + p.rho(j, c) * p.F(j, shooter) * p.E(shooter, c))
          << "patch " << j << " channel " << c;
}

TEST(SouthwellSolver, UnshotPowerNeverGrowsInClosedScenes) {
  // A shot of i changes Σ_j A_j ΔB_jc by A_i ΔB_ic (Σ_j ρ_jc F_ij − 1) (reciprocity), ≤ 0 since
  // ρ < 1 and rows sum to 1. (The 2-norm ||ΔB|| that history records need not fall: see below.)
  // The power is rebuilt from B (unshot_power_from_radiosity), which subtracts two sums of size
  // ≤ U₀/(ρ_min(1 − ρ_max)) each carrying ~(n + 3)ε relative rounding; that is the slack.
  // The rebuilt power also has to match the recorded ||ΔB||₂ = h·||E||₂ within the norm
  // inequalities for ΔB ≥ 0: A_min·||ΔB||₂ ≤ Σ A ΔB ≤ √(C·Σ A²)·||ΔB||₂.
  for (const RadiosityProblem& p : {test_cube(), test_sphere(7, 0.9)}) {
    SCOPED_TRACE("n = " + std::to_string(p.patch_count));
    const auto rho = std::minmax_element(p.reflectance.begin(), p.reflectance.end());
    ASSERT_GT(*rho.first, 0.0);
    const double u0 = [&] {
      double s = 0;
      for (double u : unshot_power_from_radiosity(p, p.emission)) s += u;
      return s;
    }();
    const double slack = 8.0 * (p.patch_count + 3) * kEps * u0 / (*rho.first * (1.0 - *rho.second));
    double area_min = p.area[0], area_squares = 0;
    for (double a : p.area) area_min = std::min(area_min, a), area_squares += a * a;
    const double channels = p.channel_count;

    std::vector<std::vector<double>> powers = {unshot_power_from_radiosity(p, p.emission)};
    ReferenceOptions options = tight_options();
    options.observer = [&](std::int64_t, std::span<const double> b) { powers.push_back(unshot_power_from_radiosity(p, b)); };
    const ReferenceResult r = solve_with("southwell", p, options);
    ASSERT_TRUE(r.converged);
    ASSERT_EQ(powers.size(), r.history.size());
    int rises = 0, mismatches = 0;
    for (std::size_t k = 0; k < powers.size(); ++k) {
      double total = 0;
      for (std::size_t c = 0; c < powers[k].size(); ++c) {
        total += powers[k][c];
        if (k > 0 && powers[k][c] > powers[k - 1][c] + slack) ++rises;
      }
      const double unshot_norm = r.history[k].relative_residual * emission_norm(p);
      if (total < area_min * unshot_norm - channels * slack ||
          total > std::sqrt(channels * area_squares) * unshot_norm + channels * slack)
        ++mismatches;
    }
    EXPECT_EQ(rises, 0);
    EXPECT_EQ(mismatches, 0);
  }
}

TEST(SouthwellSolver, RecordedTwoNormCanRise) {
  // Two equal sphere patches, both emitting 1, ρ = 0.99: shooting patch 0 moves ΔB from (1, 1)
  // to (ρ/2, 1 + ρ/2). Unshot power falls (2 → 1 + ρ) but ||ΔB||₂ rises from √2 to
  // √((ρ/2)² + (1 + ρ/2)²): the history is not monotone and nobody should assume it is.
  const double rho = 0.99;
  const RadiosityProblem p = sphere_enclosure({1.0, 1.0}, 1, {rho, rho}, {1.0, 1.0});
  ReferenceOptions options;
  options.max_row_ops = 1;
  const ReferenceResult r = solve_with("southwell", p, options);
  ASSERT_EQ(r.history.size(), 2u);
  EXPECT_DOUBLE_EQ(r.history[0].relative_residual, 1.0);
  EXPECT_DOUBLE_EQ(r.history[1].relative_residual, std::hypot(rho / 2, 1 + rho / 2) / std::sqrt(2.0));
  EXPECT_GT(r.history[1].relative_residual, r.history[0].relative_residual);
}

TEST(SouthwellSolver, ReportsTheResidualOfItsShotRadiosityNotOfB) {
  // History holds ||ΔB||₂ (the residual of S = B − ΔB); B's own residual is diag(ρ)F ΔB, no
  // larger than ||diag(ρ)F||₂ ≤ √(||·||₁·||·||_∞) times it. Both norms are taken over all channels.
  const RadiosityProblem p = asymmetric_scene(8, 3, 6);
  double norm1 = 0, norm_inf = 0;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < p.patch_count; ++i) {
      double row = 0, column = 0;
      for (int j = 0; j < p.patch_count; ++j) {
        row += p.rho(i, c) * p.F(i, j);
        column += p.rho(j, c) * p.F(j, i);
      }
      norm_inf = std::max(norm_inf, row);
      norm1 = std::max(norm1, column);
    }
  std::vector<double> b_residuals;
  ReferenceOptions options = tight_options();
  options.observer = [&](std::int64_t, std::span<const double> b) { b_residuals.push_back(true_relative_residual(p, b)); };
  const ReferenceResult r = solve_with("southwell", p, options);
  ASSERT_EQ(b_residuals.size() + 1, r.history.size());
  for (std::size_t k = 0; k < b_residuals.size(); ++k)
    EXPECT_LE(b_residuals[k], std::sqrt(norm1 * norm_inf) * r.history[k + 1].relative_residual + 1e-13) << "shot " << k + 1;
}

}  // namespace
}  // namespace radbake
