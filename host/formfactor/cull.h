// Culling: patches that can never be lit or seen leave the solve.
//
// A patch whose row of F is zero (a floor patch entirely under a block, a face inside a closed
// solid) gathers nothing, so its equation reads B_i = E_i: its radiosity is its emission (an
// emitter that sees nothing still emits; anything else is 0), and it is removed from the unknowns.
// With a reciprocal method (raycast, high, exact-unoccluded: A_i F_ij = A_j F_ji) its column is
// zero too, so no other equation mentions it and dropping it changes no other radiosity to the
// last bit. The hemicube is not reciprocal: a patch no hemicube should see may still take a few
// pixels of a neighbour's hemicube through a seam; those column entries are that method's leaks
// and go with the patch (culled_column_flux says how much energy they carried).
#pragma once

#include <span>
#include <vector>

#include "formfactor/patch_geometry.h"

namespace radbake {

struct CulledSurface {
  int surface = 0;  // as given by the caller's patch → surface map
  int patches = 0;
  double area = 0.0;  // scene units²
};

struct CullResult {
  std::vector<int> kept;           // patch ids left in the solve, ascending: reduced index → patch id
  std::vector<int> reduced_index;  // patch id → index in `reduced`, −1 for a culled patch
  std::vector<int> culled;         // patch ids removed, ascending
  double culled_area = 0.0;        // scene units²
  // Σ A_j F_ji over kept j and culled i: energy kept patches sent to culled ones (scene units²
  // per unit radiosity), 0 for a reciprocal method.
  double culled_column_flux = 0.0;
  std::vector<CulledSurface> culled_by_surface;  // surfaces with a culled patch, by surface, ascending
  FormFactorMatrix reduced;                      // F over the kept patches, rows and columns in `kept` order
};

// `patch_surface` (patch id → surface, as scene::Patch::surface) may be empty: no per-surface
// figures then. Throws std::invalid_argument when the matrix, the scene and the map disagree on
// the patch count.
CullResult cull_unseen_patches(const FormFactorScene& scene, const FormFactorMatrix& f, std::span<const int> patch_surface = {});

}  // namespace radbake
