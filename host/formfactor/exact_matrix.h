// The exact unoccluded matrix: every pair's area-to-area factor from the double contour integral,
// each unordered pair once (A_i F_ij = A_j F_ji exactly), over all cores. Exact only where nothing
// stands between two patches: an empty convex room, the open Cornell shell. Scenes with blocks or
// occluders need visibility (the raycast and high methods).
#pragma once

#include <functional>

#include "formfactor/exact/edge_pair_integral.h"
#include "formfactor/patch_geometry.h"

namespace radbake {

struct ExactMatrixOptions {
  formfactor::exact::ContourQuadrature quadrature{};
  int threads = 0;                       // 0: every core
  std::function<void(double)> progress;  // fraction done, serialised, ending at 1
};

FormFactorMatrix exact_unoccluded_form_factors(const FormFactorScene& scene, const ExactMatrixOptions& options = {});

}  // namespace radbake
