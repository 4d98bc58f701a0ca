#include "reference/reference_solver.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/reference_methods.h"

namespace radbake {
namespace reference {
namespace {

// Options that cannot mean anything are refused rather than run: a NaN tolerance would never be
// met and silently run to max_row_ops.
void validate_options(const ReferenceOptions& options) {
  if (!(options.tolerance >= 0.0))
    throw std::invalid_argument("reference solver: tolerance " + std::to_string(options.tolerance) + " must be a number ≥ 0");
  if (options.max_row_ops < 0)
    throw std::invalid_argument("reference solver: max_row_ops " + std::to_string(options.max_row_ops) + " must be ≥ 0");
}

// Without emission the answer is B = 0 exactly, and the relative residual (a ratio to ||E||)
// is taken as 0: there is nothing left to solve.
ReferenceResult dark_result(const RadiosityProblem& problem) {
  ReferenceResult result;
  result.radiosity.assign(problem.emission.size(), 0.0);
  result.history.push_back({0, 0.0});
  result.converged = true;
  return result;
}

// One more step fits when row_ops + per_step ≤ max_row_ops, written so that it cannot overflow.
bool step_fits(std::int64_t row_ops, std::int64_t per_step, std::int64_t max_row_ops) {
  return per_step <= max_row_ops && row_ops <= max_row_ops - per_step;
}

}  // namespace

double norm2(std::span<const double> values) {
  double sum_of_squares = 0.0;
  for (double v : values) sum_of_squares += v * v;
  return std::sqrt(sum_of_squares);
}

double distance2(std::span<const double> a, std::span<const double> b) {
  double sum_of_squares = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = a[k] - b[k];
    sum_of_squares += d * d;
  }
  return std::sqrt(sum_of_squares);
}

void gather_row(const RadiosityProblem& p, int patch, std::span<const double> x, std::span<double> out) {
  const auto channels = static_cast<std::size_t>(p.channel_count);
  const auto n = static_cast<std::size_t>(p.patch_count);
  const double* row = p.form_factors.data() + static_cast<std::size_t>(patch) * n;
  // Accumulate the irradiance Σ_j F_ij x_j first, walking the row of F once for all channels.
  for (std::size_t c = 0; c < channels; ++c) out[c] = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double f = row[j];
    if (f == 0.0) continue;
    for (std::size_t c = 0; c < channels; ++c) out[c] += f * x[j * channels + c];
  }
  const std::size_t base = static_cast<std::size_t>(patch) * channels;
  for (std::size_t c = 0; c < channels; ++c) out[c] = p.emission[base + c] + p.reflectance[base + c] * out[c];
}

double relative_residual(const RadiosityProblem& p, std::span<const double> x, double emission_norm) {
  const auto channels = static_cast<std::size_t>(p.channel_count);
  std::vector<double> gathered(channels);
  double sum_of_squares = 0.0;
  for (int i = 0; i < p.patch_count; ++i) {
    gather_row(p, i, x, gathered);
    for (std::size_t c = 0; c < channels; ++c) {
      const double r = gathered[c] - x[static_cast<std::size_t>(i) * channels + c];
      sum_of_squares += r * r;
    }
  }
  return std::sqrt(sum_of_squares) / emission_norm;
}

ReferenceResult MethodSolver::solve(const RadiosityProblem& problem, const ReferenceOptions& options) const {
  problem.validate();
  validate_options(options);
  const double emission_norm = norm2(problem.emission);
  if (emission_norm == 0.0) return dark_result(problem);
  return solve_emitting(problem, options, emission_norm);
}

ReferenceResult run_iterations(Iteration& iteration, const ReferenceOptions& options) {
  ReferenceResult result;
  const std::int64_t per_step = iteration.row_ops_per_step();
  double residual = iteration.relative_residual();
  result.history.push_back({0, residual});
  while (residual > options.tolerance && std::isfinite(residual) && step_fits(result.row_ops, per_step, options.max_row_ops)) {
    iteration.step();
    result.row_ops += per_step;
    residual = iteration.relative_residual();
    result.history.push_back({result.row_ops, residual});
    if (options.observer) options.observer(result.row_ops, iteration.radiosity());
  }
  const auto b = iteration.radiosity();
  result.radiosity.assign(b.begin(), b.end());
  result.converged = residual <= options.tolerance;
  return result;
}

}  // namespace reference

namespace {

constexpr std::array<std::string_view, 4> kNames = {"jacobi", "gauss-seidel", "southwell", "direct"};

}  // namespace

std::unique_ptr<ReferenceSolver> make_reference_solver(std::string_view name) {
  if (name == kNames[0]) return reference::make_jacobi();
  if (name == kNames[1]) return reference::make_gauss_seidel();
  if (name == kNames[2]) return reference::make_southwell();
  if (name == kNames[3]) return reference::make_direct();
  throw std::invalid_argument("unknown reference solver \"" + std::string(name) +
                              "\": expected jacobi, gauss-seidel, southwell or direct");
}

std::span<const std::string_view> reference_solver_names() { return kNames; }

}  // namespace radbake
