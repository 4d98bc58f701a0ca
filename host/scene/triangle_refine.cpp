#include "scene/triangle_refine.h"

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <unordered_map>

#include <glm/glm.hpp>

#include "scene/edge_key.h"

namespace radbake::scene {

namespace {

class Refiner {
 public:
  explicit Refiner(TriangleMesh mesh) : mesh_(std::move(mesh)), alive_(mesh_.triangles.size(), true) {
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) link(static_cast<int>(t));
  }

  TriangleMesh run(double max_edge) {
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {  // grows as triangles are bisected
      while (alive_[t] && length2(static_cast<int>(t), longest(static_cast<int>(t))) > max_edge * max_edge) {
        step(static_cast<int>(t));
      }
    }
    TriangleMesh out;
    out.positions = std::move(mesh_.positions);
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      if (alive_[t]) out.triangles.push_back(mesh_.triangles[t]);
    }
    return out;
  }

 private:
  // Walks the longest-edge propagation path from t and bisects its terminal pair (or the
  // terminal triangle, at the boundary).
  void step(int t) {
    for (;;) {
      const int e = longest(t);
      const int n = neighbour(t, e);
      if (n < 0) {
        bisect(t, e);
        return;
      }
      const int ne = edge_index(n, vertex(t, e), vertex(t, e + 1));
      if (longest(n) == ne) {
        const int a = vertex(t, e), b = vertex(t, e + 1);
        bisect(t, e);
        bisect(n, edge_index(n, a, b));
        return;
      }
      t = n;
    }
  }

  int vertex(int t, int k) const { return mesh_.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k % 3)]; }

  double length2(int t, int e) const {
    const glm::dvec3 d = mesh_.positions[static_cast<std::size_t>(vertex(t, e + 1))] -
                         mesh_.positions[static_cast<std::size_t>(vertex(t, e))];
    return glm::dot(d, d);
  }

  // A strict order on edges (length, then vertex ids) so that the propagation path is well defined
  // even where edges are exactly equal, as in a square's halves.
  int longest(int t) const {
    int best = 0;
    for (int e = 1; e < 3; ++e) {
      const auto key = [&](int k) {
        return std::make_tuple(length2(t, k), std::min(vertex(t, k), vertex(t, k + 1)), std::max(vertex(t, k), vertex(t, k + 1)));
      };
      if (key(e) > key(best)) best = e;
    }
    return best;
  }

  int edge_index(int t, int a, int b) const {
    for (int e = 0; e < 3; ++e) {
      if (edge_key(vertex(t, e), vertex(t, e + 1)) == edge_key(a, b)) return e;
    }
    return -1;
  }

  int neighbour(int t, int e) const {
    const auto it = edges_.find(edge_key(vertex(t, e), vertex(t, e + 1)));
    if (it == edges_.end()) return -1;
    for (int other : it->second) {
      if (other != t) return other;
    }
    return -1;
  }

  void link(int t) {
    for (int e = 0; e < 3; ++e) edges_[edge_key(vertex(t, e), vertex(t, e + 1))].push_back(t);
  }

  void unlink(int t) {
    for (int e = 0; e < 3; ++e) {
      auto& users = edges_[edge_key(vertex(t, e), vertex(t, e + 1))];
      users.erase(std::remove(users.begin(), users.end(), t), users.end());
    }
  }

  int midpoint(int a, int b) {
    const auto [it, added] = midpoints_.emplace(edge_key(a, b), static_cast<int>(mesh_.positions.size()));
    if (added) {
      mesh_.positions.push_back(0.5 *
                                (mesh_.positions[static_cast<std::size_t>(a)] + mesh_.positions[static_cast<std::size_t>(b)]));
    }
    return it->second;
  }

  void bisect(int t, int e) {
    const int a = vertex(t, e), b = vertex(t, e + 1), c = vertex(t, e + 2);
    const int m = midpoint(a, b);
    unlink(t);
    alive_[static_cast<std::size_t>(t)] = false;
    for (const std::array<int, 3>& child : {std::array<int, 3>{a, m, c}, std::array<int, 3>{m, b, c}}) {
      mesh_.triangles.push_back(child);
      alive_.push_back(true);
      link(static_cast<int>(mesh_.triangles.size()) - 1);
    }
  }

  TriangleMesh mesh_;
  std::vector<bool> alive_;
  std::unordered_map<std::uint64_t, std::vector<int>> edges_;
  std::unordered_map<std::uint64_t, int> midpoints_;
};

}  // namespace

TriangleMesh refine_triangles(TriangleMesh mesh, double max_edge) { return Refiner(std::move(mesh)).run(max_edge); }

}  // namespace radbake::scene
