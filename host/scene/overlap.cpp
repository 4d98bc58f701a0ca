#include "scene/overlap.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include <glm/glm.hpp>

#include "scene/polygon.h"

namespace radbake::scene {

namespace {

using Triangle2 = std::array<glm::dvec2, 3>;

// The face as counter-clockwise triangles in `frame` (its own orientation may be the opposite one).
std::vector<Triangle2> triangles_in(const PlanarFace& face, const std::vector<glm::dvec3>& positions, const PlaneFrame& frame) {
  std::vector<glm::dvec2> polygon;
  for (int v : face.vertices) polygon.push_back(frame.project(positions[static_cast<std::size_t>(v)]));
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  std::vector<Triangle2> out;
  for (const auto& t : triangulate(polygon)) {
    out.push_back({polygon[static_cast<std::size_t>(t[0])], polygon[static_cast<std::size_t>(t[1])],
                   polygon[static_cast<std::size_t>(t[2])]});
  }
  return out;
}

double overlap_area(const std::vector<Triangle2>& a, const std::vector<Triangle2>& b) {
  double total = 0.0;
  for (const auto& ta : a) {
    for (const auto& tb : b) total += triangle_overlap_area(ta, tb);
  }
  return total;
}

std::string describe(const PlanarFace& face, const std::vector<Material>& materials) {
  return face.where + " (material '" + materials[static_cast<std::size_t>(face.material)].name + "')";
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g%%", 100.0 * fraction);
  return text;
}

}  // namespace

void drop_overlapping_faces(std::vector<PlanarFace>& faces, const std::vector<glm::dvec3>& positions,
                            const std::vector<std::pair<int, int>>& pairs, const std::vector<Material>& materials,
                            const std::string& file, Diagnostics& out) {
  for (const auto& [i, j] : pairs) {
    PlanarFace& a = faces[static_cast<std::size_t>(i)];
    PlanarFace& b = faces[static_cast<std::size_t>(j)];
    if (a.dropped || b.dropped) continue;
    const PlaneFrame frame = PlaneFrame::from(positions[static_cast<std::size_t>(a.vertices[0])], a.normal);
    const double shared = overlap_area(triangles_in(a, positions, frame), triangles_in(b, positions, frame));
    const double smaller_area = std::min(a.area, b.area);
    if (shared <= 1e-9 * smaller_area) continue;  // touching along an edge at most

    // The inner candidate: the smaller one; of two equal ones, the later in the file.
    const bool b_inner = b.area <= a.area * (1.0 + 1e-9);
    PlanarFace& inner = b_inner ? b : a;
    PlanarFace& outer = b_inner ? a : b;
    const bool contained = shared >= (1.0 - 1e-6) * inner.area;
    const bool same_facing = glm::dot(inner.normal, outer.normal) > 0.0;
    const Material& inner_material = materials[static_cast<std::size_t>(inner.material)];

    if (!contained) {
      out.push_back({file, a.line, Action::warned,
                     describe(a, materials) + " and " + describe(b, materials) + " overlap in one plane (" +
                         percent(shared / smaller_area) +
                         " of the smaller): both kept, the overlap counts twice; cut one of them"});
      continue;
    }
    if (!same_facing) {
      inner.dropped = true;
      out.push_back({file, inner.line, Action::dropped,
                     describe(inner, materials) + " lies inside " + describe(outer, materials) +
                         " in the same plane, facing the other way: a reversed duplicate"});
    } else if (inner.material == outer.material) {
      inner.dropped = true;
      out.push_back({file, inner.line, Action::dropped,
                     describe(inner, materials) + " lies inside " + describe(outer, materials) +
                         " in the same plane with the same material: a duplicate"});
    } else if (inner_material.occluder_only()) {
      inner.dropped = true;
      out.push_back({file, inner.line, Action::dropped,
                     describe(inner, materials) + " lies on " + describe(outer, materials) +
                         " in the same plane and only occludes (a base resting on it): nothing can see it"});
    } else {
      out.push_back({file, inner.line, Action::warned,
                     describe(inner, materials) + " lies on " + describe(outer, materials) +
                         " in the same plane: both kept, that area counts twice; cut a hole in the outer face"});
    }
  }
}

}  // namespace radbake::scene
