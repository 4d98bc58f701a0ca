#include "scene/surface_grouping.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include <glm/glm.hpp>

#include "scene/polygon.h"

namespace radbake::scene {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

struct Insertion {
  double t;
  int vertex;
  bool operator<(const Insertion& o) const { return t < o.t || (t == o.t && vertex < o.vertex); }
};

// Vertices of `other` that lie inside an edge of `face`: [edge] → sorted insertions.
void find_t_junctions(const PlanarFace& face, const PlanarFace& other, const std::vector<glm::dvec3>& positions, double tolerance,
                      std::map<std::size_t, std::set<Insertion>>& into) {
  const std::size_t n = face.vertices.size();
  for (int w : other.vertices) {
    if (std::find(face.vertices.begin(), face.vertices.end(), w) != face.vertices.end()) continue;
    for (std::size_t e = 0; e < n; ++e) {
      const int a = face.vertices[e], b = face.vertices[(e + 1) % n];
      if (const auto t = point_inside_segment(positions[static_cast<std::size_t>(w)], positions[static_cast<std::size_t>(a)],
                                              positions[static_cast<std::size_t>(b)], tolerance)) {
        into[e].insert({*t, w});
      }
    }
  }
}

}  // namespace

std::vector<Surface> group_surfaces(std::vector<PlanarFace>& faces, const std::vector<glm::dvec3>& positions,
                                    const std::vector<std::pair<int, int>>& coplanar, double tolerance,
                                    const std::vector<Material>& materials, const std::string& file, Diagnostics& out) {
  // T-junctions between coplanar faces of one material: insert the vertex into the edge.
  std::vector<std::map<std::size_t, std::set<Insertion>>> insertions(faces.size());
  for (const auto& [i, j] : coplanar) {
    const PlanarFace& a = faces[static_cast<std::size_t>(i)];
    const PlanarFace& b = faces[static_cast<std::size_t>(j)];
    if (a.dropped || b.dropped || a.material != b.material) continue;
    find_t_junctions(a, b, positions, tolerance, insertions[static_cast<std::size_t>(i)]);
    find_t_junctions(b, a, positions, tolerance, insertions[static_cast<std::size_t>(j)]);
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (insertions[f].empty()) continue;
    std::vector<int> vertices;
    std::size_t added = 0;
    for (std::size_t e = 0; e < faces[f].vertices.size(); ++e) {
      vertices.push_back(faces[f].vertices[e]);
      const auto it = insertions[f].find(e);
      if (it == insertions[f].end()) continue;
      for (const Insertion& ins : it->second) {
        vertices.push_back(ins.vertex);
        ++added;
      }
    }
    faces[f].vertices = std::move(vertices);
    out.push_back({file, faces[f].line, Action::fixed,
                   faces[f].where + ": " + std::to_string(added) + (added == 1 ? " vertex" : " vertices") +
                       " of coplanar neighbours lie on its edges; inserted, so the surface has no T-junction"});
  }

  // Groups: split pieces of one polygon, and coplanar same-material faces sharing an edge.
  UnionFind groups(faces.size());
  std::unordered_map<int, int> first_piece;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].dropped || !faces[f].split) continue;
    const auto [it, inserted] = first_piece.emplace(faces[f].origin, static_cast<int>(f));
    if (!inserted) groups.join(it->second, static_cast<int>(f));
  }
  std::set<std::pair<int, int>> coplanar_set(coplanar.begin(), coplanar.end());
  std::unordered_map<std::uint64_t, std::vector<int>> edge_faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].dropped) continue;
    const auto& v = faces[f].vertices;
    for (std::size_t e = 0; e < v.size(); ++e) edge_faces[edge_key(v[e], v[(e + 1) % v.size()])].push_back(static_cast<int>(f));
  }
  for (const auto& [key, users] : edge_faces) {
    for (std::size_t x = 0; x < users.size(); ++x) {
      for (std::size_t y = x + 1; y < users.size(); ++y) {
        const int a = std::min(users[x], users[y]), b = std::max(users[x], users[y]);
        if (faces[static_cast<std::size_t>(a)].material != faces[static_cast<std::size_t>(b)].material) continue;
        if (coplanar_set.count({a, b}) != 0) groups.join(a, b);
      }
    }
  }

  std::map<int, std::vector<int>> members;  // root (the group's first face) → faces in file order
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!faces[f].dropped) members[groups.find(static_cast<int>(f))].push_back(static_cast<int>(f));
  }

  std::vector<Surface> surfaces;
  for (auto& [root, group] : members) {
    // The largest face says which way the surface faces; opposed neighbours have reversed winding.
    const int largest = *std::max_element(group.begin(), group.end(), [&](int x, int y) {
      return faces[static_cast<std::size_t>(x)].area < faces[static_cast<std::size_t>(y)].area;
    });
    const glm::dvec3 facing = faces[static_cast<std::size_t>(largest)].normal;
    Surface surface;
    surface.name = faces[static_cast<std::size_t>(root)].object;
    surface.material = faces[static_cast<std::size_t>(root)].material;
    glm::dvec3 weighted(0.0);
    for (int f : group) {
      PlanarFace& face = faces[static_cast<std::size_t>(f)];
      if (glm::dot(face.normal, facing) < 0.0) {
        std::reverse(face.vertices.begin(), face.vertices.end());
        face.normal = -face.normal;
        out.push_back({file, face.line, Action::fixed,
                       face.where + " faces the other way from the coplanar faces it shares edges with (material '" +
                           materials[static_cast<std::size_t>(face.material)].name + "'): reversed winding, flipped"});
      }
      weighted += face.area * face.normal;
      surface.area += face.area;
      surface.planar = surface.planar && !face.split;
      surface.faces.push_back({face.vertices, face.line, face.origin});
    }
    surface.normal = weighted / glm::length(weighted);  // exact for axis-aligned surfaces, unlike glm::normalize
    surfaces.push_back(std::move(surface));
  }
  return surfaces;
}

}  // namespace radbake::scene
