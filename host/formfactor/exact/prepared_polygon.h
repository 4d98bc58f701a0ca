// A polygon with what every pair it takes part in needs computed once: its plane, centre, size, area
// and edges. Building a form-factor matrix prepares each patch once and then runs n²/2 pairs, so
// the square roots and divisions here are paid n times instead of n² times.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "formfactor/exact/edge_pair_integral.h"
#include "formfactor/exact/polygon_plane.h"

namespace radbake::formfactor::exact {

class PreparedPolygon {
 public:
  // Polygons up to this many vertices (every quad and triangle) are held without allocating.
  static constexpr std::size_t kInlineVertices = 8;

  // Copies the vertices (planar, convex, counter-clockwise seen from the front).
  explicit PreparedPolygon(std::span<const glm::dvec3> vertices);

  std::span<const glm::dvec3> vertices() const { return {vertex_data(), size_}; }
  // Edge k runs from vertex k to vertex k + 1 (mod n), in the polygon's own coordinates.
  std::span<const Edge> edges() const { return {edge_data(), size_}; }
  // The plane through the centre with the unit Newell normal; a zero normal when the area is 0.
  const Plane& plane() const { return plane_; }
  const glm::dvec3& centre() const { return centre_; }  // the vertex centroid
  double radius() const { return radius_; }             // the largest centre-to-vertex distance
  double area() const { return area_; }

 private:
  const glm::dvec3* vertex_data() const { return size_ > kInlineVertices ? heap_vertices_.data() : inline_vertices_.data(); }
  const Edge* edge_data() const { return size_ > kInlineVertices ? heap_edges_.data() : inline_edges_.data(); }

  std::size_t size_ = 0;
  std::array<glm::dvec3, kInlineVertices> inline_vertices_{};
  std::array<Edge, kInlineVertices> inline_edges_{};
  std::vector<glm::dvec3> heap_vertices_;
  std::vector<Edge> heap_edges_;
  Plane plane_;
  glm::dvec3 centre_{0.0};
  double radius_ = 0.0;
  double area_ = 0.0;
};

}  // namespace radbake::formfactor::exact
