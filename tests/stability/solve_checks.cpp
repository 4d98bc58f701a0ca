#include "stability/solve_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace radbake::stability {

void expect_sane(const QuantisedScene& q, const FixedSolveResult& f, const std::string& what) {
  EXPECT_EQ(f.report.saturations, 0u) << what;
  EXPECT_EQ(f.report.error, fw::SolverError::none) << what;
  EXPECT_TRUE(f.report.stop == fw::StopReason::converged || f.report.stop == fw::StopReason::shot_limit)
      << what << ": stopped " << fw::stop_reason_name(f.report.stop);
  const double ceiling = std::ldexp(1.0, q.radiosity_bits + 1);
  ASSERT_EQ(f.radiosity_lsb.size(), q.emission.size()) << what;
  for (std::size_t k = 0; k < q.emission.size(); ++k) {
    EXPECT_GE(f.radiosity_lsb[k], q.emission[k]) << what << ": value " << k << " lost radiosity";
    EXPECT_LT(static_cast<double>(f.radiosity_lsb[k]), ceiling) << what << ": value " << k;
    EXPECT_TRUE(std::isfinite(f.radiosity[k])) << what << ": value " << k;
  }
  EXPECT_TRUE(std::isfinite(f.unshot_fraction) && f.unshot_fraction >= 0) << what;
  EXPECT_TRUE(std::isfinite(f.residue_fraction)) << what;
}

double max_relative_error(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, top = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff = std::max(diff, std::abs(a[k] - b[k]));
    top = std::max(top, std::abs(b[k]));
  }
  return diff / top;
}

double worst_error_over_bound(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& bound) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double ratio = std::abs(a[k] - b[k]) / bound[k];
    EXPECT_LE(std::abs(a[k] - b[k]), bound[k]) << "value " << k << ": " << a[k] << " against " << b[k];
    worst = std::max(worst, ratio);
  }
  return worst;
}

void print_figures(const CaseFigures& c) {
  const FixedSolveResult& f = *c.solve;
  std::printf("[stability] case %s | error %.3g | bound %.3g | shots %u (%s) | unshot %.3g | residue %.3g | columns %.3g | %s\n",
              c.name.c_str(), c.error, c.bound, f.report.shots, fw::stop_reason_name(f.report.stop), f.unshot_fraction,
              f.residue_fraction, c.column_energy_error, c.note.c_str());
  std::fflush(stdout);
}

}  // namespace radbake::stability
