// A radiosity system in double precision: the host's view of a scene after form factors.
//
// B_i = E_i + ρ_i Σ_j F_ij B_j per channel, form factors shared by the channels.
#pragma once

#include <cstddef>
#include <vector>

namespace radbake {

struct RadiosityProblem {
  int patch_count = 0;
  int channel_count = 1;
  std::vector<double> form_factors;  // row-major n×n: form_factors[i·n + j] = F_ij
  std::vector<double> area;          // [patch]
  std::vector<double> reflectance;   // [patch · channels + channel], each in [0, 1)
  std::vector<double> emission;      // [patch · channels + channel], each ≥ 0

  double F(int i, int j) const { return form_factors[static_cast<std::size_t>(i) * patch_count + j]; }
  double rho(int i, int c) const { return reflectance[static_cast<std::size_t>(i) * channel_count + c]; }
  double E(int i, int c) const { return emission[static_cast<std::size_t>(i) * channel_count + c]; }

  // Throws std::invalid_argument naming the first inconsistency (sizes, NaN, ρ ∉ [0,1), E < 0, A ≤ 0).
  void validate() const;
};

}  // namespace radbake
