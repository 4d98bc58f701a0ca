// The form factors a two-level solve needs (scene/elements.h): from every receiving element e to
// every shooting patch s, F_es, and the patch-level matrix made from them.
//
// The kernel is the high method's (high/high.h): the exact unoccluded contour integral times the
// pair's visibility, which is exactly 1 at no ray unless the conservative blocker test finds a
// triangle that could stand between e and s, and otherwise the ray caster's kernel-weighted visible
// fraction. Both run on one scene holding the patches and the elements (ids 0..n_p−1, then n_p+e),
// so that a pair's own triangles are the ones the rays and the blocker test leave out. An element
// of s is coplanar with s and gets 0, as it should.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "formfactor/exact/edge_pair_integral.h"
#include "formfactor/patch_geometry.h"

namespace radbake::formfactor {

struct ElementRows {
  int element_count = 0, patch_count = 0;
  std::vector<double> values;  // row-major [element · patch_count + patch]: F_es
  double operator()(int e, int s) const { return values[static_cast<std::size_t>(e) * patch_count + s]; }
};

struct ElementRowOptions {
  exact::ContourQuadrature quadrature{};
  int samples_per_pair = 16;  // a perfect square, as the high method's
  std::uint32_t seed = 1;
  int threads = 0;
  std::function<void(double)> progress;
};

struct ElementRowStats {
  double seconds = 0;
  std::uint64_t pairs = 0, pairs_exchanging = 0, pairs_traced = 0, rays = 0;
};

// `patches`: the shooters (and the scene's occluders); `elements`: the receivers, elements[e] lying
// in patch parent[e]. Throws std::invalid_argument for bad options or a parent out of range.
ElementRows element_form_factors(const FormFactorScene& patches, const std::vector<PatchPolygon>& elements,
                                 const std::vector<int>& parent, const ElementRowOptions& options = {},
                                 ElementRowStats* stats = nullptr);

// The patch-level matrix of the same geometry: F_ps = Σ_{e ∈ p} A_e F_es / A_p, the area-weighted
// mean of p's element rows (what the solve's column of shooter s needs of receiver p).
FormFactorMatrix patch_matrix_from_rows(const ElementRows& rows, const std::vector<PatchPolygon>& elements,
                                        const std::vector<int>& parent, const FormFactorScene& patches);

}  // namespace radbake::formfactor
