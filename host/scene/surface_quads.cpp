#include "scene/surface_quads.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include <glm/glm.hpp>

#include "scene/polygon.h"
#include "scene/edge_key.h"

namespace radbake::scene {

namespace {

// Convex and planar (to a millionth of its size) in the surface's plane.
bool convex_quad(const std::array<int, 4>& q, const std::vector<glm::dvec3>& positions, const glm::dvec3& normal) {
  std::vector<glm::dvec3> points;
  for (int v : q) points.push_back(positions[static_cast<std::size_t>(v)]);
  const double size = std::max(glm::length(points[2] - points[0]), glm::length(points[3] - points[1]));
  if (plane_deviation(points, normal) > 1e-6 * size) return false;
  return is_strictly_convex(PlaneFrame::from(points[0], normal).project(points));
}

int longest_edge(const std::vector<int>& t, const std::vector<glm::dvec3>& positions) {
  int best = 0;
  double best_length = -1.0;
  for (int e = 0; e < 3; ++e) {
    const double l = glm::length(positions[static_cast<std::size_t>(t[static_cast<std::size_t>((e + 1) % 3)])] -
                                 positions[static_cast<std::size_t>(t[static_cast<std::size_t>(e)])]);
    if (l > best_length) {
      best_length = l;
      best = e;
    }
  }
  return best;
}

}  // namespace

std::optional<std::vector<std::array<int, 4>>> surface_as_quads(const Surface& surface,
                                                                const std::vector<glm::dvec3>& positions) {
  if (!surface.planar) return std::nullopt;  // the triangles of a split polygon are not one plane
  std::vector<std::array<int, 4>> quads;
  std::vector<int> triangles;  // face indices
  for (std::size_t f = 0; f < surface.faces.size(); ++f) {
    const auto& v = surface.faces[f].vertices;
    if (v.size() == 4) {
      const std::array<int, 4> q{v[0], v[1], v[2], v[3]};
      if (!convex_quad(q, positions, surface.normal)) return std::nullopt;
      quads.push_back(q);
    } else if (v.size() == 3) {
      triangles.push_back(static_cast<int>(f));
    } else {
      return std::nullopt;
    }
  }
  // Pair each triangle with the neighbour across its longest edge, if that is the neighbour's
  // longest edge too (the diagonal of the quad they came from) and the union is a convex quad.
  std::unordered_map<std::uint64_t, std::vector<int>> across;
  for (int f : triangles) {
    const auto& v = surface.faces[static_cast<std::size_t>(f)].vertices;
    for (int e = 0; e < 3; ++e)
      across[edge_key(v[static_cast<std::size_t>(e)], v[static_cast<std::size_t>((e + 1) % 3)])].push_back(f);
  }
  std::unordered_map<int, bool> paired;
  for (int f : triangles) {
    if (paired[f]) continue;
    const auto& t = surface.faces[static_cast<std::size_t>(f)].vertices;
    const int e = longest_edge(t, positions);
    const int p = t[static_cast<std::size_t>(e)], q = t[static_cast<std::size_t>((e + 1) % 3)],
              r = t[static_cast<std::size_t>((e + 2) % 3)];
    int partner = -1;
    for (int g : across[edge_key(p, q)]) {
      if (g != f && !paired[g]) partner = g;
    }
    if (partner < 0) return std::nullopt;
    const auto& u = surface.faces[static_cast<std::size_t>(partner)].vertices;
    const int ue = longest_edge(u, positions);
    if (edge_key(u[static_cast<std::size_t>(ue)], u[static_cast<std::size_t>((ue + 1) % 3)]) != edge_key(p, q))
      return std::nullopt;
    const int s = u[static_cast<std::size_t>((ue + 2) % 3)];
    const std::array<int, 4> quad{q, r, p, s};  // t is p→q→r, the partner q→p→s
    if (!convex_quad(quad, positions, surface.normal)) return std::nullopt;
    paired[f] = paired[partner] = true;
    quads.push_back(quad);
  }
  return quads;
}

}  // namespace radbake::scene
