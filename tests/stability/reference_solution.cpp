#include "stability/reference_solution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/reference_solver.h"

namespace radbake::stability {

ReferenceSolution reference_solution(const RadiosityProblem& p) {
  const int n = p.patch_count, channels = p.channel_count;
  ReferenceSolution r;
  ReferenceOptions options;
  options.tolerance = 1e-13;
  options.max_row_ops = std::int64_t{1} << 40;
  r.radiosity = make_reference_solver(n <= 600 ? "direct" : "gauss-seidel")->solve(p, options).radiosity;

  double residual = 0, e_max = 0, x_max = 0;
  for (int i = 0; i < n; ++i) {
    double row = 0;
    for (int j = 0; j < n; ++j) row += p.F(i, j);
    for (int c = 0; c < channels; ++c) {
      const std::size_t k = static_cast<std::size_t>(i) * channels + c;
      r.gamma = std::max(r.gamma, p.rho(i, c) * row);
      long double gathered = 0;
      for (int j = 0; j < n; ++j)
        gathered += static_cast<long double>(p.F(i, j)) * r.radiosity[static_cast<std::size_t>(j) * channels + c];
      const long double rest = p.E(i, c) + p.rho(i, c) * gathered - r.radiosity[k];
      residual = std::max(residual, static_cast<double>(std::fabs(rest)));
      e_max = std::max(e_max, p.E(i, c));
      x_max = std::max(x_max, std::abs(r.radiosity[k]));
    }
  }
  if (r.gamma >= 1) throw std::domain_error("reference_solution: γ ≥ 1, no bound exists");
  r.error_bound = (residual + n * std::ldexp(1.0, -63) * (e_max + x_max)) / (1 - r.gamma);
  return r;
}

double reference_slack(const ReferenceSolution& reference, double gamma_quantised) {
  return reference.error_bound * (1 + 2 / (1 - gamma_quantised));
}

}  // namespace radbake::stability
