#include "formfactor/high/shadow_clip.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "formfactor/exact/polygon_plane.h"

namespace radbake::formfactor::high {
namespace {

// A piece of the visible region with less than this share of the target's area is a seam of
// rounding between two shadows, not something p sees (1e-12 of a patch: far below any quadrature
// error, far above the ~1e-16 slivers that rounding leaves).
constexpr double kRelativeAreaEpsilon = 1e-12;
// Distances to a shadow's edge line within this share of the target's size count as on it, and a
// shadow's vertices closer than it to the previous one are merged: rounding leaves such near
// duplicates where a clipped edge meets the pyramid, and their tiny edge, pointing any way, would
// otherwise read a piece that the shadow covers as wholly outside it.
constexpr double kRelativeLengthEpsilon = 1e-10;

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

double signed_area(const std::vector<glm::dvec2>& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) twice += cross2(polygon[k], polygon[(k + 1) % polygon.size()]);
  return 0.5 * twice;
}

// Sutherland–Hodgman against one plane, keeping signed distance ≥ 0 (vertices within `tol` of it kept
// as they are, so an edge touching the plane adds no point).
void clip3(std::span<const glm::dvec3> in, const exact::Plane& plane, double tol, std::vector<glm::dvec3>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3& a = in[k];
    const glm::dvec3& b = in[(k + 1) % n];
    double da = plane.signed_distance(a), db = plane.signed_distance(b);
    if (std::fabs(da) <= tol) da = 0.0;
    if (std::fabs(db) <= tol) db = 0.0;
    if (da >= 0.0) out.push_back(a);
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      const double t = da / (da - db);
      out.push_back(t <= 0.5 ? a + t * (b - a) : b + (1.0 - t) * (a - b));
    }
  }
  if (out.size() < 3) out.clear();
}

// The part of a convex 2D polygon on the left of the directed line s0 → s1 (d ≥ 0) and on its
// right (d ≤ 0), from the signed distances d.
void split2(const std::vector<glm::dvec2>& in, const std::vector<double>& d, std::vector<glm::dvec2>& left,
            std::vector<glm::dvec2>& right) {
  left.clear();
  right.clear();
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = (k + 1) % n;
    const glm::dvec2& a = in[k];
    const glm::dvec2& b = in[m];
    if (d[k] >= 0.0) left.push_back(a);
    if (d[k] <= 0.0) right.push_back(a);
    if ((d[k] > 0.0 && d[m] < 0.0) || (d[k] < 0.0 && d[m] > 0.0)) {
      const double t = d[k] / (d[k] - d[m]);
      const glm::dvec2 x = t <= 0.5 ? a + t * (b - a) : b + (1.0 - t) * (a - b);
      left.push_back(x);
      right.push_back(x);
    }
  }
}

}  // namespace

void ShadowClipper::set_target(std::span<const glm::dvec3> target, const exact::Plane& plane) {
  target_ = target;
  plane_ = plane;
  origin_ = exact::vertex_centroid(target);
  u_ = glm::normalize(target[1] - target[0]);
  v_ = glm::cross(plane.normal, u_);  // (u, v, n) right-handed: counter-clockwise stays so in 2D
  area_epsilon_ = kRelativeAreaEpsilon * exact::polygon_area(target);
  length_epsilon_ = kRelativeLengthEpsilon * exact::max_vertex_distance(target, origin_);
  target_2d_.clear();
  for (const glm::dvec3& x : target) target_2d_.push_back({glm::dot(x - origin_, u_), glm::dot(x - origin_, v_)});
}

void ShadowClipper::clip_to_pyramid(std::span<const glm::dvec3> polygon) {
  clipped_.assign(polygon.begin(), polygon.end());
  for (const exact::Plane& plane : pyramid_) {
    clip3(clipped_, plane, 0.0, clip_scratch_);
    clipped_.swap(clip_scratch_);
    if (clipped_.empty()) return;
  }
}

void ShadowClipper::subtract() {
  glm::dvec2 lo = shadow_[0], hi = shadow_[0];
  for (const glm::dvec2& x : shadow_) {
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  next_vertices_.clear();
  next_pieces_.clear();
  auto keep = [&](std::span<const glm::dvec2> piece) {
    next_pieces_.push_back({static_cast<std::uint32_t>(next_vertices_.size()), static_cast<std::uint32_t>(piece.size())});
    next_vertices_.insert(next_vertices_.end(), piece.begin(), piece.end());
  };
  for (const Piece& piece : pieces_) {
    const std::span<const glm::dvec2> vertices(vertices_.data() + piece.first, piece.count);
    glm::dvec2 plo = vertices[0], phi = vertices[0];
    for (const glm::dvec2& x : vertices) {
      plo = glm::min(plo, x);
      phi = glm::max(phi, x);
    }
    if (phi.x <= lo.x || plo.x >= hi.x || phi.y <= lo.y || plo.y >= hi.y) {  // apart: untouched
      keep(vertices);
      continue;
    }
    rest_.assign(vertices.begin(), vertices.end());
    for (std::size_t k = 0; k < shadow_.size() && !rest_.empty(); ++k) {
      const glm::dvec2 s0 = shadow_[k], e = shadow_[(k + 1) % shadow_.size()] - s0;
      const double length = std::sqrt(glm::dot(e, e));
      if (length == 0.0) continue;
      distances_.resize(rest_.size());
      bool any_out = false, any_in = false;
      for (std::size_t m = 0; m < rest_.size(); ++m) {
        double d = cross2(e, rest_[m] - s0) / length;
        if (std::fabs(d) <= length_epsilon_) d = 0.0;
        distances_[m] = d;
        any_out = any_out || d < 0.0;
        any_in = any_in || d > 0.0;
      }
      if (!any_out) continue;  // wholly inside this edge's half-plane
      if (!any_in) {           // wholly outside the shadow
        keep(rest_);
        rest_.clear();
        break;
      }
      split2(rest_, distances_, inside_, outside_);
      if (outside_.size() >= 3 && signed_area(outside_) > area_epsilon_) keep(outside_);
      rest_.swap(inside_);
      if (rest_.size() < 3 || signed_area(rest_) < area_epsilon_) rest_.clear();
    }
    // What is left of the piece lies inside the shadow: hidden.
  }
  vertices_.swap(next_vertices_);
  pieces_.swap(next_pieces_);
}

double ShadowClipper::factor_2d(const glm::dvec3& p, const glm::dvec3& n, std::span<const glm::dvec2> polygon) const {
  // point_to_polygon.h's contour sum, for a polygon known to lie wholly in front of p's tangent
  // plane (the target was clipped so), without its preparation and clipping.
  double sum = 0.0;
  const std::size_t count = polygon.size();
  glm::dvec3 r0 = origin_ + polygon[count - 1].x * u_ + polygon[count - 1].y * v_ - p;
  for (std::size_t k = 0; k < count; ++k) {
    const glm::dvec3 r1 = origin_ + polygon[k].x * u_ + polygon[k].y * v_ - p;
    const glm::dvec3 c = glm::cross(r0, r1);
    const double sine_term = glm::length(c);
    if (sine_term > 0.0) sum += std::atan2(sine_term, glm::dot(r0, r1)) * glm::dot(n, c) / sine_term;
    r0 = r1;
  }
  return std::max(0.0, -sum / (2.0 * std::numbers::pi));
}

ShadowClipper::PointFactors ShadowClipper::factors(const glm::dvec3& p, const glm::dvec3& n,
                                                   std::span<const BlockerPolygon> blockers) {
  PointFactors f;
  f.unoccluded = factor_2d(p, n, target_2d_);
  f.visible = f.unoccluded;
  if (f.unoccluded <= 0.0) return f;
  const double height = plane_.signed_distance(p);

  // The pyramid: in front of the target's plane and of p's tangent plane, and inside each plane
  // through p and a target edge. Not shrunk by the tolerance: a block's face standing on the target
  // must cast its shadow right up to the target's edge, or a hidden target would keep a sliver.
  const exact::Plane tangent{n, glm::dot(n, p)};
  pyramid_.clear();
  pyramid_.push_back(plane_);
  pyramid_.push_back(tangent);
  for (std::size_t k = 0; k < target_.size(); ++k) {
    const glm::dvec3 m = glm::cross(target_[k] - p, target_[(k + 1) % target_.size()] - p);
    const double length = glm::length(m);
    if (length == 0.0) continue;
    exact::Plane side{m / length, glm::dot(m / length, p)};
    if (side.signed_distance(origin_) < 0.0) side = {-side.normal, -side.offset};
    pyramid_.push_back(side);
  }

  vertices_.assign(target_2d_.begin(), target_2d_.end());
  pieces_.assign(1, Piece{0, static_cast<std::uint32_t>(target_2d_.size())});
  bool cast = false;
  for (const BlockerPolygon& blocker : blockers) {
    // Quick rejection: every corner outside one plane of the pyramid.
    bool outside = false;
    for (const exact::Plane& plane : pyramid_) {
      outside = std::all_of(blocker.begin(), blocker.end(), [&](const glm::dvec3& x) { return plane.signed_distance(x) < 0.0; });
      if (outside) break;
    }
    if (outside) continue;
    // A polygon lying in the target's plane or in p's tangent plane (a coplanar neighbour of either
    // patch, a block's foot) stands in no segment's way.
    auto lies_in = [&](const exact::Plane& plane) {
      return std::all_of(blocker.begin(), blocker.end(),
                         [&](const glm::dvec3& x) { return std::fabs(plane.signed_distance(x)) <= tolerance_; });
    };
    if (lies_in(plane_) || lies_in(tangent)) continue;
    clip_to_pyramid(blocker);
    if (clipped_.empty()) continue;
    shadow_.clear();
    for (const glm::dvec3& x : clipped_) {
      const double h = plane_.signed_distance(x);
      const glm::dvec3 q = p + (x - p) * (height / (height - h));
      const glm::dvec2 x2{glm::dot(q - origin_, u_), glm::dot(q - origin_, v_)};
      if (shadow_.empty() || glm::length(x2 - shadow_.back()) > length_epsilon_) shadow_.push_back(x2);
    }
    while (shadow_.size() > 1 && glm::length(shadow_.front() - shadow_.back()) <= length_epsilon_) shadow_.pop_back();
    if (shadow_.size() < 3) continue;
    const double area = signed_area(shadow_);
    if (std::fabs(area) < area_epsilon_) continue;
    if (area < 0.0) std::reverse(shadow_.begin(), shadow_.end());
    subtract();
    cast = true;
    if (pieces_.empty()) break;
  }
  if (!cast) return f;  // nothing falls on the target: the unoccluded factor, to the last bit

  double visible = 0.0;
  for (const Piece& piece : pieces_) visible += factor_2d(p, n, {vertices_.data() + piece.first, piece.count});
  f.visible = std::min(visible, f.unoccluded);
  return f;
}

}  // namespace radbake::formfactor::high
