// Geometry at the extremes: patch areas over six decades, two patches a 10^-4 of their size apart
// (the Cornell light hangs 1 cm under its ceiling; this is a hundred times closer, relatively),
// and a sliver of aspect 10^4. Every case: each value within testing::fixed_error_bound (its
// quantisation, unshot and rounding parts, ∞-norm) plus the reference's residual bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "fixed/fixed_solve.h"
#include "formfactor/exact/howell.h"
#include "analytic/analytic_scenes.h"
#include "stability/rectangle_room.h"
#include "stability/reference_solution.h"
#include "stability/solve_checks.h"
#include "support/fixed_error_bound.h"

namespace radbake::stability {
namespace {

FixedSolveResult solve(const QuantisedScene& q) {
  FixedSolveOptions o;
  o.tolerance = 1e-9;
  o.max_shots = 10'000'000;
  o.record_shooters = true;
  return solve_fixed(q, o);
}

double gamma_of(const QuantisedScene& q) {
  double rho = 0;
  for (std::uint16_t r : q.reflectance) rho = std::max(rho, r / 65536.0);
  return rho * q.max_row_sum;
}

// Solve, check against `exact` (analytic) or the reference solution, print the figures.
void expect_within_bound(const std::string& name, const RadiosityProblem& p, const std::vector<double>& exact, double exact_error,
                         const std::string& note) {
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve(q);
  expect_sane(q, f, name);
  EXPECT_EQ(f.report.stop, fw::StopReason::converged) << name;
  const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, exact);
  std::vector<double> per_value = bound.per_value;
  for (double& b : per_value) b += exact_error * (1 + 2 / (1 - gamma_of(q)));  // reference_solution.h
  worst_error_over_bound(f.radiosity, exact, per_value);
  const double top = *std::max_element(exact.begin(), exact.end());
  print_figures({name, max_relative_error(f.radiosity, exact), *std::max_element(per_value.begin(), per_value.end()) / top, &f,
                 q.energy_error_fraction, note});
}

void expect_within_bound(const std::string& name, const RadiosityProblem& p, const std::string& note) {
  const ReferenceSolution r = reference_solution(p);
  expect_within_bound(name, p, r.radiosity, r.error_bound, note);
}

TEST(GeometryExtremes, PatchAreasSpanningAMillionInsideASphere) {
  // 40 patches, areas 10^(6k/39): the smallest is 10^-6 of the largest and 3·10^-7 of the
  // total, so it gets (2^31 − 40) · A_0 / ΣA ≈ 640 area units (½ unit of rounding: 8·10^-4).
  const int n = 40;
  std::vector<double> area;
  for (int k = 0; k < n; ++k) area.push_back(std::pow(10.0, 6.0 * k / (n - 1)));
  std::vector<double> emission(n, 0.0);
  emission[0] = 1.0;  // the smallest patch emits (a power of 10^-6 of the largest's share)
  emission[n / 2] = 1.0;
  const RadiosityProblem p = sphere_enclosure(area, 1, std::vector<double>(n, 0.8), emission);
  const QuantisedScene q = quantise(p);
  double total = 0;
  for (double a : area) total += a;
  EXPECT_NEAR(q.area[0], (std::ldexp(1.0, 31) - n) * area[0] / total, 0.5);
  EXPECT_GE(q.area[0], 600u);
  expect_within_bound("areas spanning 10^6", p, sphere_enclosure_exact(p), 0.0,
                      "sphere 40 patches, smallest " + std::to_string(q.area[0]) + " area units");
}

TEST(GeometryExtremes, AreasBeyondTheAreaUnitAreRefusedNamingThePatch) {
  // 10^10 : 1 is more than the 2^31 area units a scene has: the small patch would get none.
  const RadiosityProblem p = sphere_enclosure({1.0, 1e10}, 1, {0.5, 0.5}, {1.0, 0.0});
  try {
    quantise(p);
    FAIL() << "a patch of 10^-10 of the scene's area was accepted";
  } catch (const std::domain_error& e) {
    std::printf("[stability] detail refused: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("patch 0 has area"), std::string::npos) << e.what();
  }
}

TEST(GeometryExtremes, ParallelSquaresAtATenThousandthOfTheirSide) {
  // Unit squares facing each other at gap 10^-4, each cut 4 × 4: opposite cells see each other
  // with F ≈ 1 − 4·10^-4, the rest leaks out at the rim. ρ = 0.9: the light bounces ~10 times.
  constexpr double kGap = 1e-4;
  std::vector<AxisRectangle> patches;
  cut_into_grid({2, 0.0, 1, {0, 1}, {0, 1}}, 4, 4, patches);
  cut_into_grid({2, kGap, -1, {0, 1}, {0, 1}}, 4, 4, patches);
  std::vector<double> emission(patches.size(), 0.0);
  emission[5] = 1.0;  // a bottom cell off the centre
  const RadiosityProblem p = rectangle_problem(patches, 0.9, emission);
  // The exact factors at this gap: the cells' exchange adds up to Howell's whole-square factor.
  double exchanged = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 16; j < 32; ++j) exchanged += p.area[static_cast<std::size_t>(i)] * p.F(i, j);
  EXPECT_NEAR(exchanged, formfactor::exact::howell::parallel_opposed_rectangles(1, 1, kGap), 1e-12);
  expect_within_bound("parallel squares at gap 10^-4", p, "32 cells, F between facing cells " + std::to_string(p.F(5, 21)));
}

TEST(GeometryExtremes, ASliverOfAspectTenThousandLightsAClosedRoom) {
  // The 96-cell cube room of side 4 with the floor's first column of cells replaced by a strip
  // 4·10^-4 wide and 4 long (aspect 10^4) beside cells 1 − 4·10^-4 wide; the sliver is the light.
  constexpr double kWidth = 4e-4;
  std::vector<AxisRectangle> patches;
  const std::vector<AxisRectangle> faces = cube_faces(4);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (f != 4) {
      cut_into_grid(faces[f], 4, 4, patches);
      continue;
    }
    patches.push_back({2, 0.0, 1, {0, kWidth}, {0, 4}});
    cut_rectangle({2, 0.0, 1, {kWidth, 4}, {0, 4}}, {1, 2, 3}, {1, 2, 3}, patches);
  }
  const std::size_t sliver = 4 * 16;
  std::vector<double> emission(patches.size(), 0.0);
  emission[sliver] = 1.0 / (kWidth * 4);  // a power of 1
  const RadiosityProblem p = rectangle_problem(patches, 0.8, emission);
  EXPECT_LT(closure_error(p), 1e-9);  // the sliver's row sums to 1 like every other
  expect_within_bound("sliver of aspect 10^4", p, "closed cube 97 patches, the sliver emits");
}

}  // namespace
}  // namespace radbake::stability
