#include "formfactor/exact/point_to_polygon.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "formfactor/exact/half_space_clip.h"
#include "formfactor/exact/polygon_plane.h"

namespace radbake::formfactor::exact {
namespace {

constexpr double kPointRelativeTolerance = 1e-12;

// The contour sum for a polygon wholly in front of the point's tangent plane (or on it).
double contour_sum(const glm::dvec3& point, const glm::dvec3& normal, std::span<const glm::dvec3> polygon) {
  double sum = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 r0 = polygon[k] - point, r1 = polygon[(k + 1) % n] - point;
    const glm::dvec3 c = glm::cross(r0, r1);
    const double sine_term = glm::length(c);  // |R_k||R_k+1| sin β
    // Zero only for a repeated vertex (β = 0): the point is off the polygon's plane, so never on an
    // edge's line.
    if (sine_term == 0.0) continue;
    // atan2 keeps β accurate for nearly parallel and nearly opposite R_k, R_k+1 alike.
    const double beta = std::atan2(sine_term, glm::dot(r0, r1));
    sum += beta * glm::dot(normal, c) / sine_term;
  }
  // Counter-clockwise seen from the front, and the point in front: R_k × R_k+1 points away from the
  // point's side, so the sum is negative for a visible polygon.
  return std::max(0.0, -sum / (2.0 * std::numbers::pi));
}

}  // namespace

double point_to_polygon(const glm::dvec3& point, const glm::dvec3& normal, const PreparedPolygon& polygon,
                        std::vector<glm::dvec3>& scratch) {
  if (polygon.vertices().size() < 3 || polygon.area() == 0.0) return 0.0;
  const double tolerance = kPointRelativeTolerance * std::max(polygon.radius(), glm::length(point - polygon.centre()));
  if (polygon.plane().signed_distance(point) <= tolerance) return 0.0;

  const Plane tangent{normal, glm::dot(normal, point)};
  switch (plane_side(polygon.vertices(), tangent, tolerance)) {
    case PlaneSide::behind_or_on: return 0.0;
    case PlaneSide::in_front: return contour_sum(point, normal, polygon.vertices());
    case PlaneSide::straddles: break;
  }
  clip_to_front(polygon.vertices(), tangent, tolerance, scratch);
  return scratch.empty() ? 0.0 : contour_sum(point, normal, scratch);
}

double point_to_polygon(const glm::dvec3& point, const glm::dvec3& normal, std::span<const glm::dvec3> polygon) {
  if (polygon.size() < 3) return 0.0;
  std::vector<glm::dvec3> scratch;  // allocates only if the polygon straddles the tangent plane
  return point_to_polygon(point, normal, PreparedPolygon(polygon), scratch);
}

}  // namespace radbake::formfactor::exact
