// Scenes for the form-factor method tests (hemicube and ray casting share this header): polygons
// made into PatchPolygons, and the configurations with known answers. Every polygon is built
// counter-clockwise seen from the side it faces, so its orientation is explicit at each call.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "formfactor/patch_geometry.h"

namespace radbake::formfactor::testing {

using Polygon = std::vector<glm::dvec3>;

// origin, origin + u, origin + u + v, origin + v: faces u × v.
inline Polygon parallelogram(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v) {
  return {origin, origin + u, origin + u + v, origin + v};
}

// A planar convex polygon as the methods see it: unit Newell normal, area centroid, area.
inline PatchPolygon make_patch(const Polygon& vertices) {
  PatchPolygon p;
  p.vertices = vertices;
  glm::dvec3 twice_area_normal(0.0), weighted(0.0);
  double twice_area = 0.0;
  for (std::size_t k = 1; k + 1 < vertices.size(); ++k) {
    const glm::dvec3 c = glm::cross(vertices[k] - vertices[0], vertices[k + 1] - vertices[0]);
    twice_area_normal += c;
    const double a = glm::length(c);
    twice_area += a;
    weighted += a * (vertices[0] + vertices[k] + vertices[k + 1]) / 3.0;
  }
  p.normal = glm::normalize(twice_area_normal);
  p.centroid = weighted / twice_area;
  p.area = 0.5 * twice_area;
  return p;
}

// The parallelogram cut into k × k equal parallelograms, row by row along v, then along u.
inline std::vector<PatchPolygon> grid(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v, int k) {
  std::vector<PatchPolygon> cells;
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a)
      cells.push_back(
          make_patch(parallelogram(origin + (double(a) / k) * u + (double(b) / k) * v, u / double(k), v / double(k))));
  return cells;
}

// Unit squares: patch 0 in z = 0 facing +z, patch 1 in z = gap facing −z, directly opposed.
inline FormFactorScene parallel_squares(double gap) {
  FormFactorScene s;
  s.patches.push_back(make_patch(parallelogram({0, 0, 0}, {1, 0, 0}, {0, 1, 0})));
  s.patches.push_back(make_patch(parallelogram({0, 0, gap}, {0, 1, 0}, {1, 0, 0})));
  return s;
}

// An axis-aligned square occluder of side `side` in the plane z = height, its lower corner at
// (x, y). Facing +z; occluders block from both sides.
inline PatchPolygon square_occluder(double x, double y, double side, double height) {
  return make_patch(parallelogram({x, y, height}, {side, 0, 0}, {0, side, 0}));
}

// Unit squares sharing the edge x = 0, 0 ≤ y ≤ 1: patch 0 the floor z = 0 (0 ≤ x ≤ 1) facing +z,
// patch 1 the wall x = 0 (0 ≤ z ≤ 1) facing +x.
inline FormFactorScene perpendicular_squares() {
  FormFactorScene s;
  s.patches.push_back(make_patch(parallelogram({0, 0, 0}, {1, 0, 0}, {0, 1, 0})));
  s.patches.push_back(make_patch(parallelogram({0, 0, 0}, {0, 1, 0}, {0, 0, 1})));
  return s;
}

// The inside of the unit cube, each face cut into k × k patches facing inwards. Faces in the order
// floor (z = 0), ceiling (z = 1), x = 0, x = 1, y = 0, y = 1; patches of face f are
// [f·k², (f + 1)·k²).
inline FormFactorScene closed_cube(int k) {
  FormFactorScene s;
  auto add = [&](const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v) {
    for (PatchPolygon& p : grid(o, u, v, k)) s.patches.push_back(std::move(p));
  };
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0});  // floor, +z
  add({0, 0, 1}, {0, 1, 0}, {1, 0, 0});  // ceiling, −z
  add({0, 0, 0}, {0, 1, 0}, {0, 0, 1});  // x = 0, +x
  add({1, 0, 0}, {0, 0, 1}, {0, 1, 0});  // x = 1, −x
  add({0, 0, 0}, {0, 0, 1}, {1, 0, 0});  // y = 0, +y
  add({0, 1, 0}, {1, 0, 0}, {0, 0, 1});  // y = 1, −y
  return s;
}

// A box [x0, x1] × [y0, y1] × [0, height] standing on the floor z = 0, its five faces (no bottom:
// it rests on the floor) facing outwards, each cut into k × k patches, appended to `s` in the order
// top, x = x0, x = x1, y = y0, y = y1. Returns the index of its first patch.
inline int add_box_on_floor(FormFactorScene& s, double x0, double x1, double y0, double y1, double height, int k) {
  const int first = static_cast<int>(s.patches.size());
  const double dx = x1 - x0, dy = y1 - y0;
  auto add = [&](const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v) {
    for (PatchPolygon& p : grid(o, u, v, k)) s.patches.push_back(std::move(p));
  };
  add({x0, y0, height}, {dx, 0, 0}, {0, dy, 0});  // top, +z
  add({x0, y0, 0}, {0, 0, height}, {0, dy, 0});   // −x
  add({x1, y0, 0}, {0, dy, 0}, {0, 0, height});   // +x
  add({x0, y0, 0}, {dx, 0, 0}, {0, 0, height});   // −y
  add({x0, y1, 0}, {0, 0, height}, {dx, 0, 0});   // +y
  return first;
}

// The scene with every vertex moved by `map` (a rigid motion, so orientations are kept) and the
// patches' normals, centroids and areas recomputed.
template <typename Map>
FormFactorScene transformed(const FormFactorScene& s, Map map) {
  FormFactorScene out;
  auto move = [&](const PatchPolygon& p) {
    Polygon v;
    for (const glm::dvec3& x : p.vertices) v.push_back(map(x));
    return make_patch(v);
  };
  for (const PatchPolygon& p : s.patches) out.patches.push_back(move(p));
  for (const PatchPolygon& p : s.occluders) out.occluders.push_back(move(p));
  return out;
}

// Σ_{i∈I} Σ_{j∈J} A_i F_ij / A_I: the factor between two groups of patches (two faces of a
// subdivided cube), comparable with the exact factor between the whole faces.
inline double group_factor(const FormFactorScene& s, const FormFactorMatrix& f, int i_begin, int i_end, int j_begin, int j_end) {
  double flux = 0.0, area = 0.0;
  for (int i = i_begin; i < i_end; ++i) {
    const double a = s.patches[static_cast<std::size_t>(i)].area;
    area += a;
    for (int j = j_begin; j < j_end; ++j) flux += a * f(i, j);
  }
  return flux / area;
}

}  // namespace radbake::formfactor::testing
