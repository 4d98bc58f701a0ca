// Rows of F above 1, brought down to 1. No row of a scene can exceed 1 (a patch cannot send more than
// all it emits), so a row sum above 1 is the form-factor method's estimation error (ray casting and
// the high method overestimate pairs that share an edge); left in, ρ·r reaches 1 for white walls and
// the solve could diverge. Each such row is scaled by 1/r_i, so its sum is 1; rows at or below 1 are
// left bit for bit. Reciprocity A_i F_ij = A_j F_ji then moves by s_i/s_j, which is measured.
#pragma once

#include <cstdint>

#include "problem/radiosity_problem.h"

namespace radbake {

struct RowNormalisation {
  std::uint32_t rows = 0;         // rows scaled down
  double max_row_sum_before = 0;  // of every row
  double max_row_sum_after = 0;
  double max_excess = 0;               // max r_i − 1 over the rows scaled
  double removed_energy_fraction = 0;  // Σ A_i (r_i − 1) over them / Σ A_i r_i over every row
  double max_reciprocity_change = 0;   // max |s_i / s_j − 1| over F_ij > 0, s the row's scale
};

RowNormalisation normalise_rows(RadiosityProblem& problem);

}  // namespace radbake
