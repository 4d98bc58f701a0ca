// The texels a polygon of texture space covers, exactly: each texel is a constant over its cell
// ([x, x + 1) × [y, y + 1) in texels), and a convex polygon's integral is the sum over the cells it
// meets of texel × the area of cell ∩ polygon (clipped, not sampled). So a patch on the red half of
// a half-red, half-blue texture reads exactly red, and one across the boundary exactly the
// area-weighted mean.
//
// Bounded work: a polygon whose bounding box meets more than kCoverageCellBudget texel cells (a
// patch over a large texture tiled many times) is integrated over coarser cells of k × k texels, k
// the smallest that keeps within the budget, each cell reading the texel at its centre: a stratified
// estimate (one sample per k² texels) instead of the exact sum.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/texture.h"

namespace radbake::scene {

inline constexpr double kCoverageCellBudget = 262144.0;  // 512 × 512 cells a polygon

struct TexelIntegral {
  glm::dvec3 sum{0.0};  // Σ texel (linear) × covered area, in UV units²
  double area = 0.0;    // the polygon's area in UV units²
};

// `uv`: a convex polygon in texture coordinates (either winding). A polygon reaching past 2^52
// texels (or not finite) integrates to nothing (area 0).
TexelIntegral integrate_texels(const Texture& texture, const std::vector<glm::dvec2>& uv);

// Sutherland–Hodgman against one axis-aligned half-plane: keeps the part with p[axis] ≥ bound
// (keep_above) or ≤ bound. Shared with the patch clipping.
std::vector<glm::dvec2> clip_axis(const std::vector<glm::dvec2>& polygon, int axis, double bound, bool keep_above);

}  // namespace radbake::scene
