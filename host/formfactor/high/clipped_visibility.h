// One thread's exact-clipping visibility for the high method: the visible fraction of a pair,
//
//     V_ij = Σ_k w_k F(dA_k → visible part of j) / Σ_k w_k F(dA_k → j),
//
// over Gauss–Legendre points dA_k of the source patch (the smaller of the two, whose size sets the
// quadrature's error): a k × k rule on the patch, then on its quarters, recursing into the cells
// where the two disagree (the penumbrae), each point's visible factor exact by shadow clipping
// (shadow_clip.h). The
// same points weigh numerator and denominator, so the quadrature's error largely cancels: V is
// exactly 1 when no shadow falls on the target from any point, exactly 0 when every point sees
// nothing, and never above 1. Deterministic: no random numbers, no rays.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formfactor/high/blocker_index.h"
#include "formfactor/high/shadow_clip.h"
#include "formfactor/raycast/pair_estimator.h"
#include "formfactor/raycast/polygon_sampler.h"

namespace radbake::formfactor::high {

class ClippedVisibility {
 public:
  // `points`: a perfect square, k × k points on the source; `scale`: the scene's size (for the
  // plane tolerance); `tolerance`: the blocker index's. The patches must outlive the object.
  ClippedVisibility(std::span<const raycast::PreparedPatch> patches, int points, double scale, double tolerance);

  // V for the pair (i, j) given the triangles that may block it (BlockerIndex::candidates).
  double visible_fraction(int i, int j, std::span<const BlockerTriangle> blockers);

  std::uint64_t points_evaluated() const { return points_evaluated_; }

 private:
  static constexpr int kMaxDepth = 3;
  struct Sums {
    double visible = 0.0, unoccluded = 0.0;
  };
  // The k × k rule over the cell [s0, s0 + size) × [t0, t0 + size) of the source's unit square.
  Sums rule(const raycast::PolygonSampler& sampler, const glm::dvec3& normal, std::span<const BlockerPolygon> blockers, double s0,
            double t0, double size);
  // The cell's integral, its quarters' rules against its own (`coarse`), recursing where they differ.
  Sums refine(const raycast::PolygonSampler& sampler, const glm::dvec3& normal, std::span<const BlockerPolygon> blockers,
              double s0, double t0, double size, const Sums& coarse, double tolerance, int depth);

  std::span<const raycast::PreparedPatch> patches_;
  int order_;  // Gauss–Legendre points per side
  double plane_tolerance_;
  ShadowClipper clipper_;
  std::uint64_t points_evaluated_ = 0;
  std::vector<glm::dvec3> source_, target_;
  std::vector<std::int32_t> owners_;
  std::vector<BlockerPolygon> polygons_;  // the pair's blockers: whole patches, occluder triangles
};

}  // namespace radbake::formfactor::high
