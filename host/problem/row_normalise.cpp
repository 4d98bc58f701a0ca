#include "problem/row_normalise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace radbake {

RowNormalisation normalise_rows(RadiosityProblem& p) {
  const int n = p.patch_count;
  RowNormalisation r;
  std::vector<double> scale(static_cast<std::size_t>(n), 1.0);
  double carried = 0, removed = 0;
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    for (int j = 0; j < n; ++j) sum += p.F(i, j);
    r.max_row_sum_before = std::max(r.max_row_sum_before, sum);
    carried += p.area[static_cast<std::size_t>(i)] * sum;
    if (sum <= 1.0) continue;  // a row that is possible stays exactly as estimated
    ++r.rows;
    r.max_excess = std::max(r.max_excess, sum - 1.0);
    removed += p.area[static_cast<std::size_t>(i)] * (sum - 1.0);
    scale[static_cast<std::size_t>(i)] = 1.0 / sum;
    for (int j = 0; j < n; ++j) p.form_factors[static_cast<std::size_t>(i) * n + j] /= sum;
  }
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      sum += p.F(i, j);
      if (r.rows > 0 && p.F(i, j) > 0)
        r.max_reciprocity_change = std::max(
            r.max_reciprocity_change, std::abs(scale[static_cast<std::size_t>(i)] / scale[static_cast<std::size_t>(j)] - 1.0));
    }
    r.max_row_sum_after = std::max(r.max_row_sum_after, sum);
  }
  r.removed_energy_fraction = carried > 0 ? removed / carried : 0.0;
  return r;
}

}  // namespace radbake
