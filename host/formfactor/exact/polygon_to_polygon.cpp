#include "formfactor/exact/polygon_to_polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/half_space_clip.h"

namespace radbake::formfactor::exact {
namespace {

constexpr double kPolygonRelativeTolerance = 1e-12;

bool vertex_less(const glm::dvec3& x, const glm::dvec3& y) {
  if (x.x != y.x) return x.x < y.x;
  if (x.y != y.y) return x.y < y.y;
  return x.z < y.z;
}

// The pair's length scale: its size, or its distance when that is larger.
double pair_scale(const PreparedPolygon& i, const PreparedPolygon& j) {
  return std::max({glm::length(j.centre() - i.centre()), i.radius(), j.radius()});
}

// The edges of j moved into the integration frame, held inline for the usual small polygons.
class FrameEdges {
 public:
  FrameEdges(std::span<const Edge> edges, const glm::dvec3& origin, double inverse_scale) : size_(edges.size()) {
    Edge* out = inline_.data();
    if (size_ > inline_.size()) {
      heap_.resize(size_);
      out = heap_.data();
    }
    for (std::size_t k = 0; k < size_; ++k)
      out[k] = {(edges[k].start - origin) * inverse_scale, edges[k].direction, edges[k].length * inverse_scale};
  }
  std::span<const Edge> edges() const { return {size_ > inline_.size() ? heap_.data() : inline_.data(), size_}; }

 private:
  std::size_t size_;
  std::array<Edge, PreparedPolygon::kInlineVertices> inline_;  // uninitialised: written before read
  std::vector<Edge> heap_;
};

// The unclipped contour sum for two polygons each wholly in front of the other.
double contour_sum(const PreparedPolygon& i, const PreparedPolygon& j, double scale, const ContourQuadrature& quadrature) {
  // Work in a frame centred on i and scaled so that the pair's size (or distance) is 1: ln r² then
  // stays near 0 for the distant edge pairs that cancel most, and the result scales back by ℓ² (the
  // ln ℓ² the scaling adds to every term cancels exactly over two closed contours, Σ_p L_p e_p = 0).
  const double inverse = 1.0 / scale;
  const FrameEdges edges_j(j.edges(), i.centre(), inverse);
  double sum = 0.0;
  for (const Edge& world : i.edges()) {
    const Edge p{(world.start - i.centre()) * inverse, world.direction, world.length * inverse};
    for (const Edge& q : edges_j.edges()) sum += edge_pair_log_integral(p, q, quadrature);
  }
  return sum * scale * scale / (4.0 * std::numbers::pi);
}

}  // namespace

double area_form_factor(const PreparedPolygon& i_in, const PreparedPolygon& j_in, const ContourQuadrature& quadrature) {
  if (i_in.vertices().size() < 3 || j_in.vertices().size() < 3)
    throw std::invalid_argument("a polygon needs at least three vertices");
  if (quadrature.order < 1 || quadrature.order > kMaxGaussLegendreOrder || !(quadrature.min_ellipse > 1.0))
    throw std::invalid_argument("contour quadrature needs an order of 1.." + std::to_string(kMaxGaussLegendreOrder) +
                                " and min_ellipse > 1");
  // One canonical order for the pair, so that (i, j) and (j, i) run identical arithmetic.
  const bool swap = std::lexicographical_compare(j_in.vertices().begin(), j_in.vertices().end(), i_in.vertices().begin(),
                                                 i_in.vertices().end(), vertex_less);
  const PreparedPolygon& i = swap ? j_in : i_in;
  const PreparedPolygon& j = swap ? i_in : j_in;
  if (i.area() == 0.0 || j.area() == 0.0) return 0.0;

  const double scale = pair_scale(i, j);
  const double tolerance = kPolygonRelativeTolerance * scale;
  // Each polygon against the other's plane. Coplanar polygons are "on" each other's planes: 0.
  const PlaneSide side_i = plane_side(i.vertices(), j.plane(), tolerance);
  if (side_i == PlaneSide::behind_or_on) return 0.0;
  const PlaneSide side_j = plane_side(j.vertices(), i.plane(), tolerance);
  if (side_j == PlaneSide::behind_or_on) return 0.0;
  if (side_i == PlaneSide::in_front && side_j == PlaneSide::in_front) return std::max(0.0, contour_sum(i, j, scale, quadrature));

  // Rare: at least one straddles the other's plane. Clip against the original planes (the product
  // of the cosines is positive exactly on the product of the two front parts), then integrate.
  std::vector<glm::dvec3> clipped;
  auto front_part = [&](const PreparedPolygon& polygon, PlaneSide side, const Plane& other) {
    if (side == PlaneSide::in_front) return polygon;
    clip_to_front(polygon.vertices(), other, tolerance, clipped);
    return PreparedPolygon(clipped);
  };
  const PreparedPolygon front_i = front_part(i, side_i, j.plane());
  const PreparedPolygon front_j = front_part(j, side_j, i.plane());
  if (front_i.vertices().size() < 3 || front_j.vertices().size() < 3) return 0.0;
  if (front_i.area() == 0.0 || front_j.area() == 0.0) return 0.0;
  return std::max(0.0, contour_sum(front_i, front_j, pair_scale(front_i, front_j), quadrature));
}

double area_form_factor(std::span<const glm::dvec3> i, std::span<const glm::dvec3> j, const ContourQuadrature& quadrature) {
  if (i.size() < 3 || j.size() < 3) throw std::invalid_argument("a polygon needs at least three vertices");
  return area_form_factor(PreparedPolygon(i), PreparedPolygon(j), quadrature);
}

double form_factor(std::span<const glm::dvec3> emitter, std::span<const glm::dvec3> receiver,
                   const ContourQuadrature& quadrature) {
  const PreparedPolygon i(emitter), j(receiver);
  return i.area() > 0.0 ? area_form_factor(i, j, quadrature) / i.area() : 0.0;
}

}  // namespace radbake::formfactor::exact
