// Oracles for the fixed-point solver, derived from the bits it used rather than tuned.
//
// replay_exact: the fixed-point run's own shot sequence replayed in double precision on the same
// quantised inputs, carrying beside each value a rigorous bound on how far the fixed-point value
// can be from it. With error feedback a receiver's rounding telescopes: its B is off by at most its
// final carry (½ LSB), its ΔB by two carries (1 LSB); each update adds 2^-17 LSB (the exact value
// taken to 2^-16), and an error already in the shooter's ΔB reaches receiver j scaled by ρ_j·F_ji.
//
// fixed_error_bound: a per-patch bound on |B_fixed − B_exact| for the original double problem:
//   quantisation  ||Kq⁻¹||∞ (||E_q − E||∞ + ||(K − Kq) B*||∞), ||Kq⁻¹||∞ ≤ 1 / (1 − γ_q)
//   unshot        γ_q / (1 − γ_q) · ||ΔB||∞  (B* − B = K⁻¹ ρF ΔB for the Southwell iterate)
//   rounding      the replay's per-patch bound
// with γ_q = max_i ρ_i^q Σ_j F^q_ij.
#pragma once

#include <cstdint>
#include <vector>

#include "fixed/fixed_solve.h"
#include "problem/radiosity_problem.h"

namespace radbake::testing {

struct Replay {
  std::vector<double> radiosity;        // exact, LSB
  std::vector<double> unshot;           // exact, LSB
  std::vector<double> radiosity_bound;  // |fixed − exact| ≤ this, LSB
  std::vector<double> unshot_bound;
};

Replay replay_exact(const QuantisedScene& scene, const std::vector<std::uint16_t>& shooters);

struct ErrorBound {
  std::vector<double> per_value;  // scene units, [patch · channels + channel]
  double quantisation = 0;        // the three parts' largest values, scene units
  double unshot = 0;
  double rounding = 0;
};

// exact: B* of the original problem (analytic or direct). fixed must have recorded its shooters.
ErrorBound fixed_error_bound(const RadiosityProblem& problem, const QuantisedScene& scene, const FixedSolveResult& fixed,
                             const std::vector<double>& exact);

}  // namespace radbake::testing
