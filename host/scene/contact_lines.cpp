#include "scene/contact_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Whether segment ab (in the plane frame) runs through the inside of convex counter-clockwise
// polygon p: its part inside is longer than the tolerance and the middle of that part is farther
// than the tolerance from every edge (a segment along an edge, the surface's boundary or a seam
// between its own polygons, cuts nothing).
bool runs_inside(const glm::dvec2& a, const glm::dvec2& b, const std::vector<glm::dvec2>& p, double tolerance) {
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 e = p[(i + 1) % p.size()] - p[i];
    const double fa = cross2(e, a - p[i]), fb = cross2(e, b - p[i]);  // ≥ 0: inside this edge
    if (fa < 0.0 && fb < 0.0) return false;
    if (fa < 0.0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0.0) t1 = std::min(t1, fa / (fa - fb));
  }
  if ((t1 - t0) * glm::length(b - a) <= tolerance) return false;
  const glm::dvec2 m = a + (b - a) * (0.5 * (t0 + t1));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 e = p[(i + 1) % p.size()] - p[i];
    if (cross2(e, m - p[i]) <= tolerance * glm::length(e)) return false;
  }
  return true;
}

// One sign for a line's normal, so the same line from two edges compares equal.
ContactLine line_through(const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 d = (b - a) / glm::length(b - a);
  glm::dvec2 n{-d.y, d.x};
  if (n.x < 0.0 || (n.x == 0.0 && n.y < 0.0)) n = -n;
  return {n, glm::dot(n, a)};
}

bool same_line(const ContactLine& x, const ContactLine& y, double tolerance) {
  return std::abs(cross2(x.normal, y.normal)) < 1e-12 && glm::dot(x.normal, y.normal) > 0.0 &&
         std::abs(x.offset - y.offset) <= tolerance;
}

}  // namespace

std::vector<ContactLine> contact_lines(const Scene& scene, int surface, const SurfacePolygons& pieces, const PlaneFrame& frame,
                                       double tolerance) {
  std::vector<std::vector<glm::dvec2>> flat;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& polygon : pieces.polygons) {
    std::vector<glm::dvec2> p;
    for (int v : polygon) {
      const glm::dvec3& x = pieces.positions[static_cast<std::size_t>(v)];
      p.push_back(frame.project(x));
      lo = glm::min(lo, x);
      hi = glm::max(hi, x);
    }
    flat.push_back(std::move(p));
  }
  lo -= glm::dvec3(tolerance);
  hi += glm::dvec3(tolerance);
  // Edges whose bounding box misses the surface's are skipped before any projection.
  auto near_box = [&](const glm::dvec3& a, const glm::dvec3& b) {
    return glm::all(glm::lessThanEqual(lo, glm::max(a, b))) && glm::all(glm::lessThanEqual(glm::min(a, b), hi));
  };
  auto near_plane = [&](const glm::dvec3& x) { return std::abs(glm::dot(x - frame.origin, frame.n)) <= tolerance; };

  std::vector<ContactLine> lines;
  for (std::size_t si = 0; si < scene.surfaces.size(); ++si) {
    if (static_cast<int>(si) == surface) continue;
    for (const Face& face : scene.surfaces[si].faces) {
      for (std::size_t k = 0; k < face.vertices.size(); ++k) {
        const glm::dvec3& a = scene.positions[static_cast<std::size_t>(face.vertices[k])];
        const glm::dvec3& b = scene.positions[static_cast<std::size_t>(face.vertices[(k + 1) % face.vertices.size()])];
        if (!near_box(a, b) || !near_plane(a) || !near_plane(b)) continue;
        const glm::dvec2 fa = frame.project(a), fb = frame.project(b);
        if (glm::length(fb - fa) <= tolerance) continue;
        const bool inside = std::any_of(flat.begin(), flat.end(),
                                        [&](const auto& p) { return runs_inside(fa, fb, p, tolerance); });
        if (!inside) continue;
        const ContactLine line = line_through(fa, fb);
        if (std::none_of(lines.begin(), lines.end(), [&](const ContactLine& l) { return same_line(l, line, tolerance); }))
          lines.push_back(line);
      }
    }
  }
  return lines;
}

SurfacePolygons split_at_contacts(const Scene& scene, int surface, SurfacePolygons pieces, double tolerance) {
  const Surface& s = scene.surfaces.at(static_cast<std::size_t>(surface));
  if (!s.planar || pieces.polygons.empty()) return pieces;
  const PlaneFrame frame = PlaneFrame::from(pieces.positions.at(static_cast<std::size_t>(pieces.polygons[0][0])), s.normal);
  const std::vector<ContactLine> lines = contact_lines(scene, surface, pieces, frame, tolerance);
  return lines.empty() ? pieces : split_along(std::move(pieces), lines, frame, tolerance);
}

std::optional<std::vector<std::array<int, 4>>> pieces_as_quads(const SurfacePolygons& pieces, const glm::dvec3& normal) {
  std::vector<std::array<int, 4>> quads;
  for (const auto& p : pieces.polygons) {
    if (p.size() != 4) return std::nullopt;
    std::vector<glm::dvec3> points;
    for (int v : p) points.push_back(pieces.positions[static_cast<std::size_t>(v)]);
    if (!is_strictly_convex(PlaneFrame::from(points[0], normal).project(points))) return std::nullopt;
    quads.push_back({p[0], p[1], p[2], p[3]});
  }
  return quads;
}

TriangleMesh pieces_as_triangles(const SurfacePolygons& pieces, const glm::dvec3& normal) {
  TriangleMesh mesh;
  mesh.positions = pieces.positions;
  for (const auto& p : pieces.polygons) {
    if (p.size() == 3) {
      mesh.triangles.push_back({p[0], p[1], p[2]});
      continue;
    }
    std::vector<glm::dvec3> points;
    for (int v : p) points.push_back(pieces.positions[static_cast<std::size_t>(v)]);
    // A convex piece: ear clipping cannot fail on it; it keeps collinear corners as vertices.
    for (const auto& t : triangulate(PlaneFrame::from(points[0], normal).project(points)))
      mesh.triangles.push_back(
          {p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])], p[static_cast<std::size_t>(t[2])]});
  }
  return mesh;
}

SurfacePolygons split_along(SurfacePolygons pieces, const std::vector<ContactLine>& lines, const PlaneFrame& frame,
                            double tolerance) {
  for (const ContactLine& line : lines) {
    // Signed distances, per vertex: shared vertices are classified once, so neighbours agree.
    std::vector<double> side(pieces.positions.size());
    for (std::size_t v = 0; v < pieces.positions.size(); ++v) {
      const double d = glm::dot(line.normal, frame.project(pieces.positions[v])) - line.offset;
      side[v] = std::abs(d) <= tolerance ? 0.0 : d;
    }
    std::map<std::pair<int, int>, int> crossing;  // edge (lower, higher vertex) → its new point
    auto point_on = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = crossing.find(key);
      if (it != crossing.end()) return it->second;
      const int lo = key.first, hi = key.second;
      const double t = side[static_cast<std::size_t>(lo)] /
                       (side[static_cast<std::size_t>(lo)] - side[static_cast<std::size_t>(hi)]);
      const glm::dvec3 &pa = pieces.positions[static_cast<std::size_t>(lo)], &pb = pieces.positions[static_cast<std::size_t>(hi)];
      const int id = static_cast<int>(pieces.positions.size());
      pieces.positions.push_back(pa + (pb - pa) * t);
      crossing.emplace(key, id);
      return id;
    };
    std::vector<std::vector<int>> out;
    for (const auto& polygon : pieces.polygons) {
      const bool below = std::any_of(polygon.begin(), polygon.end(),
                                     [&](int v) { return side[static_cast<std::size_t>(v)] < 0.0; });
      const bool above = std::any_of(polygon.begin(), polygon.end(),
                                     [&](int v) { return side[static_cast<std::size_t>(v)] > 0.0; });
      if (!(below && above)) {
        out.push_back(polygon);
        continue;
      }
      std::vector<int> negative, positive;
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const int a = polygon[k], b = polygon[(k + 1) % polygon.size()];
        const double sa = side[static_cast<std::size_t>(a)], sb = side[static_cast<std::size_t>(b)];
        if (sa <= 0.0) negative.push_back(a);
        if (sa >= 0.0) positive.push_back(a);
        if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) {
          const int m = point_on(a, b);
          negative.push_back(m);
          positive.push_back(m);
        }
      }
      out.push_back(std::move(negative));
      out.push_back(std::move(positive));
    }
    pieces.polygons = std::move(out);
  }
  return pieces;
}

}  // namespace radbake::scene
