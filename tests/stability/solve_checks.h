// What every stability case asserts of a fixed-point result, and the one line of figures each
// prints for docs/stability.md ("[stability] case ...", so a grep collects the table).
#pragma once

#include <string>
#include <vector>

#include "fixed/fixed_solve.h"

namespace radbake::stability {

// No wrap, no saturation, no NaN, a real stop: the core never clamped (saturations 0); every B is
// at least its emission (B only ever gains, so a wrapped add would show as a loss) and below
// 2^(radiosity_bits + 1) (the scale puts the exact bound at 2^radiosity_bits); every value in
// scene units is finite; the solve stopped for a named reason, not an error.
void expect_sane(const QuantisedScene& scene, const FixedSolveResult& solve, const std::string& what);

// max_k |a_k − b_k| / max_k |b_k|.
double max_relative_error(const std::vector<double>& a, const std::vector<double>& b);

// Every value within its bound; the worst ratio |a − b| / bound (≤ 1 when the test passes).
double worst_error_over_bound(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& bound);

struct CaseFigures {
  std::string name;
  double error = 0;  // relative to the largest exact value
  double bound = 0;  // the derived bound, same scale
  const FixedSolveResult* solve = nullptr;
  double column_energy_error = 0;  // the quantiser's report: (C^q − C) / C, > 0 created, < 0 lost
  std::string note;
};

// One line: [stability] case NAME | error E | bound B | shots S (STOP) | unshot U | residue R | columns C | NOTE
void print_figures(const CaseFigures& figures);

}  // namespace radbake::stability
