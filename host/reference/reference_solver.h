// Double-precision reference solvers: the yardstick for the fixed-point core and for every
// speed/accuracy measurement. One interface, four methods (DESIGN.md §1):
//   jacobi        every unknown from the previous iterate, one sweep = n row operations
//   gauss-seidel  like Jacobi, using values already updated in the sweep
//   southwell     progressive refinement: shoot the patch with the largest unshot power
//                 Σ_c ΔB_c·A (the same rule as the fixed-point core), one shot = one column
//   direct        Eigen LU of K = I − diag(ρ)F per channel, for small n
//
// A "row operation" is one row or one column of F touched for all channels.
// The residual recorded is ||E − K x||₂ / ||E||₂ over all channels, x being the method's own
// iterate: B for Jacobi and Gauss–Seidel, the shot radiosity S = B − ΔB for Southwell, whose
// residual is exactly ΔB.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "problem/radiosity_problem.h"

namespace radbake {

struct ResidualSample {
  std::int64_t row_ops;
  double relative_residual;
};

struct ReferenceOptions {
  double tolerance = 1e-9;             // stop when the relative residual is at most this
  std::int64_t max_row_ops = 1 << 30;  // and never do more than this many row operations
  // Called after each sweep (Jacobi, Gauss–Seidel) or shot (Southwell) with the row operations
  // so far and the current radiosity estimate B ([patch · channels + channel]).
  std::function<void(std::int64_t row_ops, std::span<const double> radiosity)> observer;
};

struct ReferenceResult {
  std::vector<double> radiosity;        // [patch · channels + channel]
  std::vector<ResidualSample> history;  // one sample per sweep or shot, starting at 0 row ops
  std::int64_t row_ops = 0;
  bool converged = false;
};

class ReferenceSolver {
 public:
  virtual ~ReferenceSolver() = default;
  virtual std::string_view name() const = 0;
  // Validates the problem first (std::invalid_argument on bad input).
  virtual ReferenceResult solve(const RadiosityProblem& problem, const ReferenceOptions& options) const = 0;
};

// "jacobi", "gauss-seidel", "southwell", "direct"; throws std::invalid_argument for any other name.
std::unique_ptr<ReferenceSolver> make_reference_solver(std::string_view name);

// The names make_reference_solver accepts, in that order.
std::span<const std::string_view> reference_solver_names();

}  // namespace radbake
