#include "scene/planar_faces.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "scene/polygon.h"
#include "scene/number_text.h"

namespace radbake::scene {

namespace {

std::vector<glm::dvec3> points_of(const std::vector<int>& vertices, const std::vector<glm::dvec3>& positions) {
  std::vector<glm::dvec3> points;
  points.reserve(vertices.size());
  for (int v : vertices) points.push_back(positions[static_cast<std::size_t>(v)]);
  return points;
}

double diameter(const std::vector<glm::dvec3>& points) {
  double d = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) d = std::max(d, glm::length(points[i] - points[j]));
  }
  return d;
}

glm::dvec3 unit_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0);
}

// A non-planar quad's two splits: along 0–2 or along 1–3. The better one folds less (its two
// triangle normals agree more); a near tie goes to the shorter diagonal (better-shaped triangles).
std::vector<std::vector<int>> split_quad(const std::vector<int>& q, const std::vector<glm::dvec3>& p, std::string& along) {
  const std::vector<std::vector<int>> split02{{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
  const std::vector<std::vector<int>> split13{{q[0], q[1], q[3]}, {q[1], q[2], q[3]}};
  const double fold02 = glm::dot(unit_normal(p[0], p[1], p[2]), unit_normal(p[0], p[2], p[3]));
  const double fold13 = glm::dot(unit_normal(p[0], p[1], p[3]), unit_normal(p[1], p[2], p[3]));
  bool use02 = fold02 > fold13;
  if (std::abs(fold02 - fold13) <= 1e-9) use02 = glm::length(p[2] - p[0]) <= glm::length(p[3] - p[1]);
  along = use02 ? "1 and 3" : "2 and 4";
  return use02 ? split02 : split13;
}

}  // namespace

std::vector<PlanarFace> make_planar_faces(const RawScene& raw, const std::vector<int>& weld_index,
                                          const std::vector<glm::dvec3>& positions, double tolerance, Diagnostics& out) {
  std::vector<PlanarFace> faces;
  // Smaller than a square of the tolerance's side: nothing to see, nothing to solve.
  const double extent_area_floor = tolerance * tolerance;
  for (std::size_t i = 0; i < raw.faces.size(); ++i) {
    const RawFace& rf = raw.faces[i];
    // Weld, then drop consecutive repeats: "f 1 2 2 3" and a welded pair are the same thing.
    std::vector<int> vertices;
    for (int v : rf.vertices) {
      const int w = weld_index[static_cast<std::size_t>(v)];
      if (vertices.empty() || vertices.back() != w) vertices.push_back(w);
    }
    while (vertices.size() > 1 && vertices.front() == vertices.back()) vertices.pop_back();
    if (vertices.size() < 3) {
      out.push_back({raw.source, rf.line, Action::dropped,
                     rf.where + " has fewer than 3 distinct vertices (points closer than " + number_text(tolerance, 3) +
                         " are one): it has no area"});
      continue;
    }
    const std::vector<glm::dvec3> points = points_of(vertices, positions);
    const glm::dvec3 n = newell_normal(points);
    const double area = 0.5 * glm::length(n);
    if (area <= extent_area_floor) {
      out.push_back({raw.source, rf.line, Action::dropped, rf.where + " has no area (its vertices are collinear)"});
      continue;
    }
    const glm::dvec3 unit = n / (2.0 * area);
    PlanarFace base;
    base.material = rf.material;
    base.line = rf.line;
    base.object = rf.object;
    base.where = rf.where;
    base.origin = static_cast<int>(i);

    const double deviation = vertices.size() > 3 ? plane_deviation(points, unit) : 0.0;
    if (deviation <= tolerance) {
      const PlaneFrame frame = PlaneFrame::from(points[0], unit);
      if (!is_simple(frame.project(points))) {
        throw SceneError(raw.source, rf.line, rf.where + " crosses itself (or repeats a vertex): it has no defined area");
      }
      PlanarFace face = base;
      face.vertices = std::move(vertices);
      face.normal = unit;
      face.area = area;
      faces.push_back(std::move(face));
      continue;
    }

    // Not planar: triangles are.
    std::vector<std::vector<int>> pieces;
    std::string along;
    if (vertices.size() == 4) {
      pieces = split_quad(vertices, points, along);
    } else {
      const PlaneFrame frame = PlaneFrame::from(points[0], unit);
      const auto triangles = triangulate(frame.project(points));
      if (triangles.empty()) {
        throw SceneError(raw.source, rf.line, rf.where + " is neither planar nor a simple polygon in its mean plane");
      }
      for (const auto& t : triangles) {
        pieces.push_back({vertices[static_cast<std::size_t>(t[0])], vertices[static_cast<std::size_t>(t[1])],
                          vertices[static_cast<std::size_t>(t[2])]});
      }
    }
    std::string message = rf.where + " is not planar: a vertex lies " + number_text(deviation, 3) +
                          " units from its mean plane (" + number_text(100.0 * deviation / diameter(points), 3) +
                          "% of its size); split into " + std::to_string(pieces.size()) + " triangles";
    if (!along.empty()) message += " along the diagonal between its vertices " + along;
    out.push_back({raw.source, rf.line, Action::fixed, message});
    for (auto& piece : pieces) {
      const std::vector<glm::dvec3> tp = points_of(piece, positions);
      const glm::dvec3 tn = newell_normal(tp);
      const double ta = 0.5 * glm::length(tn);
      if (ta <= extent_area_floor) continue;
      PlanarFace face = base;
      face.vertices = std::move(piece);
      face.normal = tn / (2.0 * ta);
      face.area = ta;
      face.split = true;
      faces.push_back(std::move(face));
    }
  }
  return faces;
}

}  // namespace radbake::scene
