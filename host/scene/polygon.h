// Geometry of planar polygons, shared by the loaders' policies and the mesher.
//
// 3-D polygons are measured with Newell's method (exact for planar polygons, the least-squares
// normal for non-planar ones). 2-D work (triangulation, convexity, overlap) happens in a frame
// of the polygon's plane oriented so that counter-clockwise in 2-D is counter-clockwise seen
// from the front.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace radbake::scene {

// Newell's normal: its length is twice the area, its direction the front (counter-clockwise).
glm::dvec3 newell_normal(const std::vector<glm::dvec3>& points);
double polygon_area(const std::vector<glm::dvec3>& points);
// The area centroid (not the vertex mean), from a fan of signed triangle areas.
glm::dvec3 polygon_centroid(const std::vector<glm::dvec3>& points);
// The largest distance of a vertex from the plane through the vertex mean with the unit normal.
double plane_deviation(const std::vector<glm::dvec3>& points, const glm::dvec3& unit_normal);

// An orthonormal frame of a plane: u × v = n, so 2-D counter-clockwise is counter-clockwise
// seen from +n.
struct PlaneFrame {
  glm::dvec3 origin{0.0};
  glm::dvec3 u{1.0, 0.0, 0.0};
  glm::dvec3 v{0.0, 1.0, 0.0};
  glm::dvec3 n{0.0, 0.0, 1.0};

  static PlaneFrame from(const glm::dvec3& origin, const glm::dvec3& unit_normal);
  glm::dvec2 project(const glm::dvec3& p) const;
  std::vector<glm::dvec2> project(const std::vector<glm::dvec3>& points) const;
};

double signed_area(const std::vector<glm::dvec2>& polygon);
// No two non-adjacent edges touch and no two vertices coincide.
bool is_simple(const std::vector<glm::dvec2>& polygon);
// Every corner turns left by more than `tolerance` (a cross product relative to the edge
// lengths): collinear corners do not count as convex.
bool is_strictly_convex(const std::vector<glm::dvec2>& polygon, double tolerance = 1e-9);

// Ear clipping of a simple counter-clockwise polygon; every vertex is used (collinear ones
// too, so a vertex on an edge never becomes a T-junction). Empty when it fails.
std::vector<std::array<int, 3>> triangulate(const std::vector<glm::dvec2>& polygon);

// Area of the intersection of two counter-clockwise triangles (Sutherland–Hodgman).
double triangle_overlap_area(const std::array<glm::dvec2, 3>& a, const std::array<glm::dvec2, 3>& b);

// Where p lies strictly inside segment ab, within `tolerance` of it: the parameter in (0, 1).
std::optional<double> point_inside_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, double tolerance);

}  // namespace radbake::scene
