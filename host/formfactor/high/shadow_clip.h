// Exact point-to-polygon visibility by shadow clipping, as NIST View3D computes obstructed view
// factors: from a point p, each blocking triangle is clipped to the pyramid with apex p over the
// target polygon, projected from p onto the target's plane, and the shadows so cast are subtracted
// from the target; what is left is exactly the part of the target p sees, and
//
//     F(dA_p → visible part) = Σ over its convex pieces of the contour formula (point_to_polygon.h).
//
// So the only error left in an area-to-area factor is that of the outer quadrature over the source
// patch, whose integrand (the visible point factor) is continuous: no sampling noise, unlike rays.
//
// The pyramid clip comes first so that nothing is projected from behind p or beyond the target:
// a blocker is kept only inside the planes through p and each target edge, in front of the
// target's plane and in front of the plane through p with the source's normal; a blocker lying in
// either plane (within the tolerance: a coplanar neighbour, a block's foot) casts nothing. Every kept point x then projects to p
// + (x − p)·H/(H − h(x)) inside the target, H and h(x) the heights of p and x over the target's plane. Subtraction works in 2D on
// the target's plane: the remaining visible region is a list of convex pieces, each cut by the shadow's edge lines into the parts
// outside it (kept) and the part inside (dropped). Pieces thinner than rounding (the seams between shadows of adjacent triangles)
// are dropped, so a target wholly hidden behind a meshed face leaves nothing: exactly 0.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "formfactor/exact/polygon_plane.h"
#include "formfactor/high/blocker_index.h"

namespace radbake::formfactor::high {

// A convex polygon that may block (a whole patch, or an occluder's triangle), its vertices held by
// the caller.
using BlockerPolygon = std::span<const glm::dvec3>;

class ShadowClipper {
 public:
  // `tolerance`: the distance (scene units) within which a point counts as on a plane, as the
  // blocker index's.
  explicit ShadowClipper(double tolerance) : tolerance_(tolerance) {}

  // The target for the points that follow: planar, convex, counter-clockwise seen from the front
  // of `plane` (its plane), at least three vertices, wholly in front of every point's tangent plane.
  // The caller keeps it alive.
  void set_target(std::span<const glm::dvec3> target, const exact::Plane& plane);

  struct PointFactors {
    double unoccluded = 0.0;  // F(dA_p → target)
    double visible = 0.0;     // F(dA_p → the part no blocker hides); == unoccluded when none casts onto it
  };
  // For p with unit normal n (the source's) and the polygons that may block.
  PointFactors factors(const glm::dvec3& p, const glm::dvec3& n, std::span<const BlockerPolygon> blockers);

 private:
  // A convex piece of the visible region: `count` vertices of a vertex buffer from `first`.
  struct Piece {
    std::uint32_t first, count;
  };
  // The part of `polygon` (3D) inside the pyramid of p, into clipped_ (empty if none).
  void clip_to_pyramid(std::span<const glm::dvec3> polygon);
  // The visible region minus the convex polygon shadow_ (counter-clockwise).
  void subtract();
  // F(dA_p → a polygon of the target's plane given in 2D), by the contour formula.
  double factor_2d(const glm::dvec3& p, const glm::dvec3& n, std::span<const glm::dvec2> polygon) const;

  double tolerance_;
  std::span<const glm::dvec3> target_;
  exact::Plane plane_;
  glm::dvec3 origin_{0.0}, u_{0.0}, v_{0.0};  // the 2D frame on the target's plane
  double area_epsilon_ = 0.0;                 // pieces below this area are rounding
  double length_epsilon_ = 0.0;               // distances below this length are rounding
  // Per point: the pyramid's planes (kept side positive), and scratch reused from point to point.
  std::vector<exact::Plane> pyramid_;
  std::vector<glm::dvec3> clipped_, clip_scratch_;
  std::vector<glm::dvec2> target_2d_, vertices_, next_vertices_, shadow_, rest_, inside_, outside_;
  std::vector<Piece> pieces_, next_pieces_;
  std::vector<double> distances_;
};

}  // namespace radbake::formfactor::high
