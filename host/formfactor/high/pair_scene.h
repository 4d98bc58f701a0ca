// What every pair of the high kernel (high/high.h) reads, built once per scene: the Embree
// occlusion scene, the conservative blocker index, and each patch prepared for the exact kernel and
// the ray sampler. The patch matrix (high.cpp) and a two-level solve's element rows
// (formfactor/element_rows.cpp) build it alike, so that both levels' pairs see the same scene at
// the same tolerances.
#pragma once

#include <vector>

#include "formfactor/high/blocker_index.h"
#include "formfactor/patch_geometry.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"

namespace radbake::formfactor::high {

// What touches a pair's region within this share of the scene's size does not enter it: far above
// the rounding of vertices on a shared plane (~1e-16 of the scene), far below any real blocker.
inline constexpr double kRelativeBlockerTolerance = 1e-9;

struct PairScene {
  // `scene` must outlive this; `threads` as the methods' options (0: all) for building the BVH.
  PairScene(const FormFactorScene& scene, int threads);
  PairScene(const PairScene&) = delete;
  PairScene& operator=(const PairScene&) = delete;

  double scale;  // the scene's diagonal, the unit of the tolerances
  raycast::OcclusionScene occlusion;
  BlockerIndex blockers;
  std::vector<raycast::PreparedPatch> prepared;  // [patch id]

  double blocker_tolerance() const { return kRelativeBlockerTolerance * scale; }
};

}  // namespace radbake::formfactor::high
