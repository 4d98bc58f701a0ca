#include "formfactor/exact/half_space_clip.h"

#include <cmath>

namespace radbake::formfactor::exact {
namespace {

// Distances within the tolerance become exactly 0, so a vertex on the plane is emitted once (as a
// kept vertex) and never again as the crossing point of an edge that merely touches the plane.
double snapped_distance(const Plane& plane, const glm::dvec3& x, double tolerance) {
  const double d = plane.signed_distance(x);
  return std::fabs(d) <= tolerance ? 0.0 : d;
}

}  // namespace

PlaneSide plane_side(std::span<const glm::dvec3> polygon, const Plane& plane, double tolerance) {
  bool front = false, behind = false;
  for (const glm::dvec3& v : polygon) {
    const double d = snapped_distance(plane, v, tolerance);
    front |= d > 0.0;
    behind |= d < 0.0;
  }
  if (!front) return PlaneSide::behind_or_on;
  return behind ? PlaneSide::straddles : PlaneSide::in_front;
}

void clip_to_front(std::span<const glm::dvec3> polygon, const Plane& plane, double tolerance, std::vector<glm::dvec3>& out) {
  out.clear();
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3& a = polygon[k];
    const glm::dvec3& b = polygon[(k + 1) % n];
    const double da = snapped_distance(plane, a, tolerance), db = snapped_distance(plane, b, tolerance);
    if (da >= 0.0) out.push_back(a);
    // A strict crossing: the point where the edge meets the plane, from the end nearer to it.
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      const double t = da / (da - db);
      out.push_back(t <= 0.5 ? a + t * (b - a) : b + (1.0 - t) * (a - b));
    }
  }
  if (out.size() < 3) out.clear();
}

}  // namespace radbake::formfactor::exact
