// The double-precision answer a stability case is judged against, with a rigorous bound on how far
// it can itself be from the exact B*: whatever produced x, ||x − B*||∞ ≤ ||E − (I − K) x||∞ / (1 − γ),
// γ = max_i ρ_i Σ_j F_ij < 1 (||(I − K)⁻¹||∞ ≤ 1 / (1 − γ)); the residual is evaluated in long
// double, so its own rounding (n · 2^-63 · (||E||∞ + ||x||∞)) is added.
#pragma once

#include <vector>

#include "problem/radiosity_problem.h"

namespace radbake::stability {

struct ReferenceSolution {
  std::vector<double> radiosity;  // [patch · channels + channel]
  double error_bound = 0;         // ||radiosity − B*||∞, the problem's units
  double gamma = 0;               // max ρ · row sum
};

// Direct (Eigen LU) up to 600 patches, Gauss–Seidel to a relative residual of 1e-13 beyond
// (an LU of thousands of patches takes minutes in the sanitizer build). Throws std::domain_error
// when γ ≥ 1 (no bound exists).
ReferenceSolution reference_solution(const RadiosityProblem& problem);

// Slack to add to testing::fixed_error_bound when it was given x instead of B*: its quantisation
// term uses (K − Kq) x, off by at most ||K − Kq||∞ ||x − B*||∞ ≤ 2 · error_bound, divided by
// 1 − γ_q; and the comparison itself is against x, off by error_bound once more.
double reference_slack(const ReferenceSolution& reference, double gamma_quantised);

}  // namespace radbake::stability
