#include "scene/contact_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include <glm/glm.hpp>

#include "scene/delaunay_flip.h"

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

// Whether `line` runs parallel (to 1e-9 in angle) to an edge of one of the pieces: a contact
// square to the surface, not turned on it.
bool parallel_to_a_side(const ContactLine& line, const SurfacePolygons& pieces, const PlaneFrame& frame) {
  for (const auto& polygon : pieces.polygons)
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const glm::dvec2 e = frame.project(pieces.positions[static_cast<std::size_t>(polygon[(k + 1) % polygon.size()])]) -
                           frame.project(pieces.positions[static_cast<std::size_t>(polygon[k])]);
      if (std::abs(glm::dot(line.normal, e)) <= 1e-9 * glm::length(e)) return true;
    }
  return false;
}

}  // namespace

std::vector<ContactSegment> contact_segments(const Scene& scene, int surface, const SurfacePolygons& pieces,
                                             const PlaneFrame& frame, double tolerance) {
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

  std::vector<ContactSegment> segments;
  for (std::size_t si = 0; si < scene.surfaces.size(); ++si) {
    if (static_cast<int>(si) == surface) continue;
    for (const Face& face : scene.surfaces[si].faces) {
      const bool standing = !std::all_of(face.vertices.begin(), face.vertices.end(),
                                         [&](int v) { return near_plane(scene.positions[static_cast<std::size_t>(v)]); });
      for (std::size_t k = 0; k < face.vertices.size(); ++k) {
        const glm::dvec3& a = scene.positions[static_cast<std::size_t>(face.vertices[k])];
        const glm::dvec3& b = scene.positions[static_cast<std::size_t>(face.vertices[(k + 1) % face.vertices.size()])];
        if (!near_box(a, b) || !near_plane(a) || !near_plane(b)) continue;
        const glm::dvec2 fa = frame.project(a), fb = frame.project(b);
        if (glm::length(fb - fa) <= tolerance) continue;
        const bool inside = std::any_of(flat.begin(), flat.end(),
                                        [&](const auto& p) { return runs_inside(fa, fb, p, tolerance); });
        if (!inside) continue;
        // The same edge from two faces (a box's side and its bottom) once.
        const auto same = [&](const ContactSegment& c) {
          return (glm::length(c.a - fa) <= tolerance && glm::length(c.b - fb) <= tolerance) ||
                 (glm::length(c.a - fb) <= tolerance && glm::length(c.b - fa) <= tolerance);
        };
        const auto known = std::find_if(segments.begin(), segments.end(), same);
        if (known == segments.end()) segments.push_back({fa, fb, standing});
        else known->standing = known->standing || standing;
      }
    }
  }
  return segments;
}

std::vector<ContactLine> lines_of(const std::vector<ContactSegment>& segments, double tolerance) {
  std::vector<ContactLine> lines;
  for (const ContactSegment& c : segments) {
    ContactLine line = line_through(c.a, c.b);
    line.standing = c.standing;
    const auto known = std::find_if(lines.begin(), lines.end(),
                                    [&](const ContactLine& l) { return same_line(l, line, tolerance); });
    if (known == lines.end()) lines.push_back(line);
    else known->standing = known->standing || line.standing;
  }
  return lines;
}

std::vector<ContactLine> graded_lines(const std::vector<ContactLine>& lines, const SurfacePolygons& pieces,
                                      const PlaneFrame& frame, double step, double tolerance) {
  std::vector<ContactLine> chosen;
  if (step <= 0.0) return chosen;
  const std::vector<glm::dvec2> flat = frame.project(pieces.positions);
  const auto crosses_inside = [&](const ContactLine& l) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& polygon : pieces.polygons)
      for (int v : polygon) {
        const double d = glm::dot(l.normal, flat[static_cast<std::size_t>(v)]) - l.offset;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    return lo < -tolerance && hi > tolerance;
  };
  const auto clear_of = [&](const std::vector<ContactLine>& others, const ContactLine& l) {
    return std::none_of(others.begin(), others.end(), [&](const ContactLine& o) { return same_line(o, l, 0.5 * step); });
  };
  // In order of direction and offset, so the choice does not depend on the order of the faces.
  std::vector<ContactLine> sorted = lines;
  std::sort(sorted.begin(), sorted.end(), [](const ContactLine& a, const ContactLine& b) {
    return std::tie(a.normal.x, a.normal.y, a.offset) < std::tie(b.normal.x, b.normal.y, b.offset);
  });
  for (const ContactLine& line : sorted) {
    if (!line.standing) continue;
    for (const double side : {-1.0, 1.0}) {
      const ContactLine l{line.normal, line.offset + side * step};
      if (crosses_inside(l) && clear_of(lines, l) && clear_of(chosen, l)) chosen.push_back(l);
    }
  }
  return chosen;
}

SurfacePolygons split_at_contacts(const Scene& scene, int surface, SurfacePolygons pieces, double tolerance, double grading) {
  const Surface& s = scene.surfaces.at(static_cast<std::size_t>(surface));
  if (!s.planar || pieces.polygons.empty()) return pieces;
  const PlaneFrame frame = PlaneFrame::from(pieces.positions.at(static_cast<std::size_t>(pieces.polygons[0][0])), s.normal);
  const std::vector<ContactSegment> segments = contact_segments(scene, surface, pieces, frame, tolerance);
  if (segments.empty()) return pieces;
  // Whole lines where they keep every piece a quad (contacts parallel to the surface's sides, as
  // in the furnished rooms: the grid then cuts them as the references are meshed); else only the
  // pieces each contact runs through: whole lines at an angle (the Cornell box's turned blocks)
  // cross one another all over the floor and leave slivers thinner than a lightmap texel.
  const std::vector<ContactLine> lines = lines_of(segments, tolerance);
  if (std::all_of(lines.begin(), lines.end(), [&](const ContactLine& l) { return parallel_to_a_side(l, pieces, frame); })) {
    SurfacePolygons whole = split_along(pieces, lines, frame, tolerance);
    if (pieces_as_quads(whole, s.normal))
      return split_along(std::move(whole), graded_lines(lines, pieces, frame, grading, tolerance), frame, tolerance);
  }
  SurfacePolygons cut = split_at_segments(std::move(pieces), segments, frame, tolerance);
  for (const ContactSegment& c : segments)
    cut.contacts.push_back({frame.origin + frame.u * c.a.x + frame.v * c.a.y, frame.origin + frame.u * c.b.x + frame.v * c.b.y});
  return cut;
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
    // A convex piece: ear clipping cannot fail on it; it keeps collinear corners as vertices. Its
    // fans are then flipped to the piece's Delaunay triangulation (scene/delaunay_flip.h).
    const std::vector<glm::dvec2> flat = PlaneFrame::from(points[0], normal).project(points);
    for (const auto& t : pieces.contacts.empty() ? triangulate(flat) : flip_to_delaunay(flat, triangulate(flat)))
      mesh.triangles.push_back(
          {p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])], p[static_cast<std::size_t>(t[2])]});
  }
  return mesh;
}

namespace {

// The contacts of `pieces` in `frame`, and whether an edge a–b of `flat` lies along one.
struct ContactEdges {
  std::vector<ContactSegment> contacts;
  double tolerance = 0.0;

  ContactEdges(const SurfacePolygons& pieces, const PlaneFrame& frame, double tol) : tolerance(tol) {
    for (const auto& c : pieces.contacts) contacts.push_back({frame.project(c[0]), frame.project(c[1])});
  }
  bool on_one(const glm::dvec2& p) const {
    return std::any_of(contacts.begin(), contacts.end(), [&](const ContactSegment& c) { return on(c, p); });
  }
  bool along_one(const glm::dvec2& p, const glm::dvec2& q) const {
    return std::any_of(contacts.begin(), contacts.end(), [&](const ContactSegment& c) { return on(c, p) && on(c, q); });
  }
  bool on(const ContactSegment& c, const glm::dvec2& p) const {
    const glm::dvec2 d = c.b - c.a;
    const double length = glm::length(d), t = glm::dot(p - c.a, d) / length;
    return std::abs(cross2(d, p - c.a)) / length <= tolerance && t >= -tolerance && t <= length + tolerance;
  }
};

}  // namespace

TriangleMesh smoothed_clear_of_contacts(TriangleMesh mesh, const SurfacePolygons& pieces, const glm::dvec3& normal,
                                        double tolerance) {
  if (pieces.contacts.empty() || mesh.positions.empty()) return mesh;
  const PlaneFrame frame = PlaneFrame::from(mesh.positions[0], normal);
  std::vector<glm::dvec2> flat = frame.project(mesh.positions);
  const ContactEdges contacts(pieces, frame, tolerance);
  const auto fixed_edge = [&](int a, int b) {
    return contacts.along_one(flat[static_cast<std::size_t>(a)], flat[static_cast<std::size_t>(b)]);
  };
  for (int round = 0; round < 4; ++round) {
    // Fixed: the surface's boundary (an edge of one triangle) and the contacts.
    std::map<std::pair<int, int>, int> edge_count;
    std::vector<std::vector<std::size_t>> around(mesh.positions.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        ++edge_count[std::minmax(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])];
        around[static_cast<std::size_t>(mesh.triangles[t][k])].push_back(t);
      }
    std::vector<bool> fixed(mesh.positions.size(), false);
    for (const auto& [edge, count] : edge_count)
      if (count == 1) fixed[static_cast<std::size_t>(edge.first)] = fixed[static_cast<std::size_t>(edge.second)] = true;
    for (std::size_t v = 0; v < flat.size(); ++v) fixed[v] = fixed[v] || contacts.on_one(flat[v]);
    // Each free vertex to the mean of its neighbours, where every triangle around it stays turned
    // the same way and no thinner than it was.
    for (std::size_t v = 0; v < flat.size(); ++v) {
      if (fixed[v] || around[v].empty()) continue;
      glm::dvec2 sum(0.0);
      int n = 0;
      for (std::size_t t : around[v])
        for (int w : mesh.triangles[t])
          if (static_cast<std::size_t>(w) != v) {
            sum += flat[static_cast<std::size_t>(w)];
            ++n;
          }
      const glm::dvec2 old = flat[v];
      const auto worst = [&]() {
        double q = std::numeric_limits<double>::infinity();
        for (std::size_t t : around[v]) {
          const glm::dvec2 a = flat[static_cast<std::size_t>(mesh.triangles[t][0])],
                           b = flat[static_cast<std::size_t>(mesh.triangles[t][1])],
                           c = flat[static_cast<std::size_t>(mesh.triangles[t][2])];
          q = std::min(q, cross2(b - a, c - a) / (glm::length(b - a) + glm::length(c - b) + glm::length(a - c)));
        }
        return q;
      };
      const double before = worst();
      flat[v] = sum / static_cast<double>(n);
      if (!(worst() > before)) flat[v] = old;
    }
    mesh.triangles = flip_to_delaunay(flat, std::move(mesh.triangles), fixed_edge);
  }
  for (std::size_t v = 0; v < flat.size(); ++v) mesh.positions[v] = frame.origin + frame.u * flat[v].x + frame.v * flat[v].y;
  return mesh;
}

std::vector<std::vector<int>> merge_slivers(const TriangleMesh& mesh, const SurfacePolygons& pieces, const glm::dvec3& normal,
                                            double tolerance, double min_inradius) {
  std::vector<std::vector<int>> patches;
  for (const auto& t : mesh.triangles) patches.push_back({t[0], t[1], t[2]});
  if (pieces.contacts.empty() || mesh.positions.empty()) return patches;
  const PlaneFrame frame = PlaneFrame::from(mesh.positions[0], normal);
  const std::vector<glm::dvec2> flat = frame.project(mesh.positions);
  const auto at = [&](int v) { return flat[static_cast<std::size_t>(v)]; };
  const ContactEdges contacts(pieces, frame, tolerance);
  const auto along_contact = [&](int a, int b) { return contacts.along_one(at(a), at(b)); };
  // Inradius = 2 × area / perimeter.
  std::vector<double> inradius;
  for (const auto& t : mesh.triangles) {
    const glm::dvec2 a = at(t[0]), b = at(t[1]), c = at(t[2]);
    inradius.push_back(std::abs(cross2(b - a, c - a)) / (glm::length(b - a) + glm::length(c - b) + glm::length(a - c)));
  }
  std::map<std::pair<int, int>, std::size_t> owner;  // directed edge → its triangle
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) owner[{mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]}] = t;
  std::vector<std::size_t> order(mesh.triangles.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return inradius[x] < inradius[y]; });
  std::vector<bool> merged(mesh.triangles.size(), false);
  for (std::size_t i : order) {
    if (inradius[i] >= min_inradius) break;
    if (merged[i]) continue;
    std::size_t best = i;
    std::vector<int> quad;
    for (std::size_t k = 0; k < 3; ++k) {
      const int a = mesh.triangles[i][k], b = mesh.triangles[i][(k + 1) % 3], c = mesh.triangles[i][(k + 2) % 3];
      const auto across = owner.find({b, a});
      if (across == owner.end() || merged[across->second] || along_contact(a, b)) continue;
      const std::size_t j = across->second;
      int d = -1;
      for (int v : mesh.triangles[j])
        if (v != a && v != b) d = v;
      // a, d, b, c: the two triangles' union, counter-clockwise.
      const std::vector<glm::dvec2> q{at(a), at(d), at(b), at(c)};
      if (!is_strictly_convex(q)) continue;
      if (best == i || inradius[j] > inradius[best]) {
        best = j;
        quad = {a, d, b, c};
      }
    }
    if (best == i) continue;
    merged[i] = merged[best] = true;
    patches[i] = std::move(quad);
    patches[best].clear();
  }
  patches.erase(std::remove_if(patches.begin(), patches.end(), [](const std::vector<int>& p) { return p.empty(); }),
                patches.end());
  return patches;
}

namespace {

// The pieces `cut(polygon)` asks for split along `line`; a vertex within `tolerance` of it counts
// as on it. A new point on an edge is shared by both polygons on that edge: one that is not cut
// gets it as a vertex between the edge's ends (it stays convex, the point lies on its edge), so no
// T-junction is left.
template <typename Cut>
void split_by(SurfacePolygons& pieces, const ContactLine& line, const PlaneFrame& frame, double tolerance, const Cut& cut) {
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
  std::vector<std::size_t> kept;  // indices into out of the polygons left whole
  for (std::size_t i = 0; i < pieces.polygons.size(); ++i) {
    const std::vector<int>& polygon = pieces.polygons[i];
    const bool below = std::any_of(polygon.begin(), polygon.end(),
                                   [&](int v) { return side[static_cast<std::size_t>(v)] < 0.0; });
    const bool above = std::any_of(polygon.begin(), polygon.end(),
                                   [&](int v) { return side[static_cast<std::size_t>(v)] > 0.0; });
    if (!(below && above) || !cut(i)) {
      kept.push_back(out.size());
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
  for (std::size_t i : kept) {
    std::vector<int> with;
    const std::vector<int>& polygon = out[i];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      with.push_back(polygon[k]);
      const auto it = crossing.find(std::minmax(polygon[k], polygon[(k + 1) % polygon.size()]));
      if (it != crossing.end()) with.push_back(it->second);
    }
    out[i] = std::move(with);
  }
  pieces.polygons = std::move(out);
}

std::vector<glm::dvec2> flat_polygon(const SurfacePolygons& pieces, const std::vector<int>& polygon, const PlaneFrame& frame) {
  std::vector<glm::dvec2> p;
  for (int v : polygon) p.push_back(frame.project(pieces.positions[static_cast<std::size_t>(v)]));
  return p;
}

}  // namespace

SurfacePolygons split_along(SurfacePolygons pieces, const std::vector<ContactLine>& lines, const PlaneFrame& frame,
                            double tolerance) {
  for (const ContactLine& line : lines) split_by(pieces, line, frame, tolerance, [](std::size_t) { return true; });
  return pieces;
}

SurfacePolygons split_at_segments(SurfacePolygons pieces, const std::vector<ContactSegment>& segments, const PlaneFrame& frame,
                                  double tolerance) {
  for (const ContactSegment& c : segments) {
    std::vector<bool> through(pieces.polygons.size());
    for (std::size_t i = 0; i < pieces.polygons.size(); ++i)
      through[i] = runs_inside(c.a, c.b, flat_polygon(pieces, pieces.polygons[i], frame), tolerance);
    split_by(pieces, line_through(c.a, c.b), frame, tolerance, [&](std::size_t i) { return through[i]; });
  }
  return pieces;
}

}  // namespace radbake::scene
