#include "scene/quad_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include <glm/glm.hpp>

namespace radbake::scene {

int pieces_for(double length, double patch_size) {
  return std::max(1, static_cast<int>(std::ceil(length / (patch_size * kPatchSizeSlack))));
}

QuadGrid grid_quads(const std::vector<glm::dvec3>& corners, const std::vector<std::array<int, 4>>& quads, double patch_size) {
  // Edges, and for each quad its four edge ids: e_k runs from corner k to corner k+1.
  std::unordered_map<std::uint64_t, int> edge_id;
  std::vector<std::array<int, 2>> edge_ends;  // (first, second) vertex, by position
  std::vector<std::array<int, 4>> quad_edges(quads.size());
  for (std::size_t q = 0; q < quads.size(); ++q) {
    for (int k = 0; k < 4; ++k) {
      const int a = quads[q][static_cast<std::size_t>(k)], b = quads[q][static_cast<std::size_t>((k + 1) % 4)];
      const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
      const auto [it, added] = edge_id.emplace(key, static_cast<int>(edge_ends.size()));
      // Cut from the lexicographically smaller end: another surface sharing this edge with the same
      // count (the light in its ceiling hole) then gets bit-identical points.
      const glm::dvec3 &pa = corners[static_cast<std::size_t>(a)], &pb = corners[static_cast<std::size_t>(b)];
      const bool a_first = std::tie(pa.x, pa.y, pa.z) < std::tie(pb.x, pb.y, pb.z);
      if (added) edge_ends.push_back({a_first ? a : b, a_first ? b : a});
      quad_edges[q][static_cast<std::size_t>(k)] = it->second;
    }
  }

  // Classes of edges that must share a count: opposite edges of every quad.
  std::vector<int> parent(edge_ends.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const auto& e : quad_edges) {
    parent[static_cast<std::size_t>(find(e[0]))] = find(e[2]);
    parent[static_cast<std::size_t>(find(e[1]))] = find(e[3]);
  }
  std::vector<double> longest(edge_ends.size(), 0.0);
  for (std::size_t e = 0; e < edge_ends.size(); ++e) {
    const double length = glm::length(corners[static_cast<std::size_t>(edge_ends[e][1])] -
                                      corners[static_cast<std::size_t>(edge_ends[e][0])]);
    double& l = longest[static_cast<std::size_t>(find(static_cast<int>(e)))];
    l = std::max(l, length);
  }

  QuadGrid grid;
  grid.positions = corners;
  // Points along each edge from its first to its second vertex, ends included.
  std::vector<std::vector<int>> edge_points(edge_ends.size());
  for (std::size_t e = 0; e < edge_ends.size(); ++e) {
    const int n = pieces_for(longest[static_cast<std::size_t>(find(static_cast<int>(e)))], patch_size);
    const glm::dvec3 a = corners[static_cast<std::size_t>(edge_ends[e][0])];
    const glm::dvec3 b = corners[static_cast<std::size_t>(edge_ends[e][1])];
    edge_points[e].push_back(edge_ends[e][0]);
    for (int s = 1; s < n; ++s) {
      edge_points[e].push_back(static_cast<int>(grid.positions.size()));
      grid.positions.push_back(a + (b - a) * (static_cast<double>(s) / n));
    }
    edge_points[e].push_back(edge_ends[e][1]);
  }
  // The s-th point from `from` along edge e.
  auto along = [&](int e, int from, int s) {
    const auto& pts = edge_points[static_cast<std::size_t>(e)];
    const int n = static_cast<int>(pts.size()) - 1;
    return from == edge_ends[static_cast<std::size_t>(e)][0] ? pts[static_cast<std::size_t>(s)]
                                                             : pts[static_cast<std::size_t>(n - s)];
  };

  for (std::size_t q = 0; q < quads.size(); ++q) {
    const auto& c = quads[q];
    const auto& e = quad_edges[q];
    const int n = static_cast<int>(edge_points[static_cast<std::size_t>(e[0])].size()) - 1;  // along c0 → c1 (and c3 → c2)
    const int m = static_cast<int>(edge_points[static_cast<std::size_t>(e[3])].size()) - 1;  // along c0 → c3 (and c1 → c2)
    std::vector<int> g(static_cast<std::size_t>((n + 1) * (m + 1)));
    auto at = [&](int i, int j) -> int& { return g[static_cast<std::size_t>(j * (n + 1) + i)]; };
    for (int i = 0; i <= n; ++i) {
      at(i, 0) = along(e[0], c[0], i);
      at(i, m) = along(e[2], c[3], i);
    }
    for (int j = 1; j < m; ++j) {
      at(0, j) = along(e[3], c[0], j);
      at(n, j) = along(e[1], c[1], j);
      for (int i = 1; i < n; ++i) {
        const glm::dvec3 bottom = grid.positions[static_cast<std::size_t>(at(i, 0))];
        const glm::dvec3 top = grid.positions[static_cast<std::size_t>(at(i, m))];
        at(i, j) = static_cast<int>(grid.positions.size());
        grid.positions.push_back(bottom + (top - bottom) * (static_cast<double>(j) / m));
      }
    }
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < n; ++i) grid.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return grid;
}

}  // namespace radbake::scene
