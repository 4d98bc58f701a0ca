// Keeping the part of a convex polygon in front of a plane. Both kernels need it: a surface behind
// the receiver's tangent plane (or behind the other polygon's plane) exchanges nothing, but the
// contour formulas integrate signed cosines and would count it with the wrong sign.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "formfactor/exact/polygon_plane.h"

namespace radbake::formfactor::exact {

// Where a polygon lies relative to a plane. Vertices within `tolerance` of the plane count as on it,
// so a neighbour that touches the plane along an edge is wholly in front, not a sliver of straddling.
enum class PlaneSide {
  in_front,      // no vertex behind, at least one strictly in front: use the polygon as it is
  behind_or_on,  // no vertex strictly in front: it contributes nothing
  straddles,     // some vertices on each side: clip it
};

PlaneSide plane_side(std::span<const glm::dvec3> polygon, const Plane& plane, double tolerance);

// The part of a convex polygon with signed distance ≥ 0 (Sutherland–Hodgman against one plane),
// vertices within `tolerance` of the plane kept as they are. Replaces `out` (its capacity is reused).
void clip_to_front(std::span<const glm::dvec3> polygon, const Plane& plane, double tolerance, std::vector<glm::dvec3>& out);

}  // namespace radbake::formfactor::exact
