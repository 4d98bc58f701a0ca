#include "formfactor/exact/polygon_plane.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace radbake::formfactor::exact {

double Plane::signed_distance(const glm::dvec3& x) const { return glm::dot(normal, x) - offset; }

glm::dvec3 newell_normal(std::span<const glm::dvec3> polygon) {
  // Edge vectors from the first vertex keep the cross products small for polygons far from the origin.
  glm::dvec3 sum(0.0);
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) sum += glm::cross(polygon[k] - polygon[0], polygon[k + 1] - polygon[0]);
  return sum;
}

double polygon_area(std::span<const glm::dvec3> polygon) { return glm::length(newell_normal(polygon)) / 2; }

glm::dvec3 vertex_centroid(std::span<const glm::dvec3> polygon) {
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& v : polygon) sum += v;
  return polygon.empty() ? sum : sum / static_cast<double>(polygon.size());
}

Plane polygon_plane(std::span<const glm::dvec3> polygon) {
  const glm::dvec3 n = newell_normal(polygon);
  const double length = glm::length(n);
  if (length == 0.0) return {};
  const glm::dvec3 unit = n / length;
  return {unit, glm::dot(unit, vertex_centroid(polygon))};
}

double max_vertex_distance(std::span<const glm::dvec3> polygon, const glm::dvec3& centre) {
  double d = 0.0;
  for (const glm::dvec3& v : polygon) d = std::max(d, glm::length(v - centre));
  return d;
}

}  // namespace radbake::formfactor::exact
