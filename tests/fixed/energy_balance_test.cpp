// Closed enclosures, where energy balance and the furnace give exact answers.
//
// The shooting algebra, per channel with uniform reflectance ρ (quantised ρ_q): shot k takes the
// shooter's unshot power u_k and gives receivers ρ_q·c_k·u_k, c_k = Σ_j A_j F^q_ji / A_i the
// quantised column's energy (1 in a closed scene, up to rounding), less what the receivers' carries
// hold back. Summing over the shots, with U the unshot power, P = Σ A·B and R = Σ A·carry at the end:
//     (1 − ρ_q)·P = U_0 − ρ_q·U_f − R + ρ_q·Σ_k (c_k − 1)·u_k
// up to 2^-17 LSB per update; so the result is exact up to the unshot power left, the residue the
// core reports (|R| ≤ ½ LSB · Σ A), and the column rounding, which the quantised data bounds:
// |c_k − 1| ≤ ε'.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "fixed/fixed_solve.h"
#include "reference/reference_solver.h"
#include "analytic/analytic_scenes.h"
#include "support/fixed_error_bound.h"

namespace radbake {
namespace {

std::vector<double> unequal_areas(int n) {
  std::vector<double> a(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = 1.0 + 0.37 * (i % 5) + 0.05 * i;
  return a;
}

double column_energy_spread(const QuantisedScene& q) {
  double worst = 0;
  for (int i = 0; i < q.patch_count; ++i) {
    double carried = 0;
    for (int j = 0; j < q.patch_count; ++j) carried += q.area[j] * q.form_factor(j, i);
    worst = std::max(worst, std::abs(carried / q.area[i] - 1.0));
  }
  return worst;
}

struct Balance {
  double identity_gap;    // |(1 − ρ_q)P − (U_0 − ρ_q U_f − R)|, LSB·area
  double identity_bound;  // ρ_q ε' X + 1 (the residue carry)
  double error;           // |P − Σ A E / (1 − ρ)| / that, relative
  double bound;           // derived from the bits and the stop rule, relative
};

// One channel, uniform ρ, a sphere of n patches with unequal areas and one emitter.
Balance balance(int n, double rho, bool equal_areas, double tolerance) {
  std::vector<double> area = equal_areas ? std::vector<double>(static_cast<std::size_t>(n), 1.0) : unequal_areas(n);
  std::vector<double> e(static_cast<std::size_t>(n), 0.0);
  e[0] = 3.0;
  e[static_cast<std::size_t>(n) / 2] = 1.0;
  const RadiosityProblem p = sphere_enclosure(area, 1, std::vector<double>(static_cast<std::size_t>(n), rho), e);
  const QuantisedScene q = quantise(p);
  const FixedSolveResult f = solve_fixed(q, {tolerance, 50'000'000, false});
  EXPECT_EQ(f.report.stop, fw::StopReason::converged);
  EXPECT_EQ(f.report.saturations, 0u);

  const double rho_q = q.reflectance[0] / 65536.0;
  double p_fixed = 0;
  for (int i = 0; i < n; ++i) p_fixed += static_cast<double>(q.area[i]) * f.radiosity_lsb[i];
  const double u0 = static_cast<double>(f.report.emitted_power);
  const double uf = static_cast<double>(f.report.unshot_power);
  const double r = static_cast<double>(f.report.residue_q16) / 65536.0;
  const double area_total = std::accumulate(q.area.begin(), q.area.end(), 0.0);
  const double eps = column_energy_spread(q);
  const double shot_total = (u0 + std::abs(r)) / (1 - rho_q * (1 + eps));  // X ≥ Σ u_k

  Balance b;
  b.identity_gap = std::abs((1 - rho_q) * p_fixed - (u0 - rho_q * uf - r));
  b.identity_bound = rho_q * eps * shot_total + f.report.shots * area_total / (1 << 17) + 1e-12 * u0;
  EXPECT_LE(std::abs(r), 0.5 * area_total);

  // Against the analytic total, in the target's units.
  double p_exact = 0;
  for (int i = 0; i < n; ++i) p_exact += area[i] * e[i];
  p_exact *= q.area_scale * q.radiosity_scale / (1 - rho);
  b.error = std::abs(p_fixed - p_exact) / p_exact;
  // Emission and area rounding (½ LSB, ½ area unit each), ρ rounding (≤ 2^-17), then the algebra
  // above with the a-priori residue bound ½ LSB · Σ A.
  double emission_rounding = 0;
  for (int i = 0; i < n; ++i) emission_rounding += 0.5 * q.area[i] + 0.5 * q.emission[i] + 0.5;
  const double residue_bound = 0.5 * area_total + f.report.shots * area_total / (1 << 17);
  const double rho_rounding = std::abs(1 / (1 - rho_q) - 1 / (1 - rho)) * (1 - rho);
  b.bound = rho_rounding + (emission_rounding / (1 - rho_q)) / p_exact +
            (rho_q * uf + residue_bound + rho_q * eps * shot_total) / (1 - rho_q) / p_exact;
  return b;
}

TEST(EnergyBalance, ClosedEnclosureTotalMatchesEmittedOverOneMinusRho) {
  for (double rho : {0.0, 0.5, 0.9, 0.99, 0.999}) {
    const Balance b = balance(24, rho, false, 1e-7);
    EXPECT_LE(b.identity_gap, b.identity_bound) << "ρ " << rho;
    EXPECT_LE(b.error, b.bound) << "ρ " << rho;
    // The bound is a real constraint, not a formality: tighter than 1% even at ρ = 0.999.
    EXPECT_LT(b.bound, 1e-2) << "ρ " << rho;
  }
}

TEST(EnergyBalance, WithEqualAreasTheColumnsAreExactAndSoIsTheAccounting) {
  // Columns of n equal factors 1/n are exact in binary for n a power of two: ε' = 0, and only the
  // 2^-17 LSB per update separates the identity's two sides.
  for (double rho : {0.5, 0.9, 0.999}) {
    const Balance b = balance(16, rho, true, 1e-7);
    EXPECT_LE(b.identity_gap, b.identity_bound) << "ρ " << rho;
    EXPECT_LE(b.error, b.bound) << "ρ " << rho;
  }
}

TEST(EnergyBalance, FurnaceGivesEveryPatchEmissionOverOneMinusRho) {
  for (double rho : {0.0, 0.5, 0.9, 0.99}) {
    const int n = 20;
    const RadiosityProblem p = sphere_enclosure(unequal_areas(n), 3, std::vector<double>(3 * n, rho),
                                                std::vector<double>(3 * n, 2.0));
    const QuantisedScene q = quantise(p);
    const FixedSolveResult f = solve_fixed(q, {1e-8, 10'000'000, true});
    const std::vector<double> exact(3 * n, 2.0 / (1 - rho));
    const std::vector<double> analytic = sphere_enclosure_exact(p);
    for (std::size_t k = 0; k < exact.size(); ++k) ASSERT_NEAR(analytic[k], exact[k], 1e-12 * exact[k]);
    const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, exact);
    for (std::size_t k = 0; k < exact.size(); ++k)
      EXPECT_NEAR(f.radiosity[k], exact[k], bound.per_value[k]) << "ρ " << rho << " value " << k;
    // A bound worth having: under 1% even at ρ = 0.99, where 1/(1 − ρ) multiplies the form-factor
    // rounding (row sums off by about 1e-5 at 16 bits) a hundredfold.
    EXPECT_LT(bound.per_value[0], 1e-2 * exact[0]) << "ρ " << rho;
  }
}

TEST(EnergyBalance, InsideASphereEveryPatchMatchesTheExactSolution) {
  for (int n : {1, 2, 7, 32, 100}) {
    std::vector<double> rho(3 * static_cast<std::size_t>(n)), e(3 * static_cast<std::size_t>(n), 0.0);
    for (std::size_t k = 0; k < rho.size(); ++k) rho[k] = 0.2 + 0.7 * static_cast<double>((k * 7) % 11) / 10.0;
    e[0] = 5, e[1] = 1, e[2] = 0.5;
    if (n > 3) e[3 * 3 + 2] = 4;
    const RadiosityProblem p = sphere_enclosure(unequal_areas(n), 3, rho, e);
    const QuantisedScene q = quantise(p);
    const FixedSolveResult f = solve_fixed(q, {1e-7, 10'000'000, true});
    const std::vector<double> exact = sphere_enclosure_exact(p);
    const testing::ErrorBound bound = testing::fixed_error_bound(p, q, f, exact);
    for (std::size_t k = 0; k < exact.size(); ++k)
      EXPECT_NEAR(f.radiosity[k], exact[k], bound.per_value[k]) << "n " << n << " value " << k;
  }
}

}  // namespace
}  // namespace radbake
