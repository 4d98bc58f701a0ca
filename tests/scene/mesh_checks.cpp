#include "mesh_checks.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scene/polygon.h"

namespace radbake::scene::testing {

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (std::size_t i = 0; i < lines.size() && i < 10; ++i) text += lines[i] + "\n";
  if (lines.size() > 10) text += "... and " + std::to_string(lines.size() - 10) + " more\n";
  return text;
}

std::vector<int> vertices_of(const Patch& p) { return {p.vertices.begin(), p.vertices.begin() + p.vertex_count}; }

}  // namespace

double patch_area(const PatchMesh& mesh, int surface) {
  double area = 0.0;
  for (const Patch& p : mesh.patches) {
    if (p.surface == surface) area += p.area;
  }
  return area;
}

double longest_edge(const PatchMesh& mesh, int surface) {
  double longest = 0.0;
  for (const Patch& p : mesh.patches) {
    if (p.surface != surface) continue;
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto a = static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)]);
      const auto b = static_cast<std::size_t>(p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)]);
      longest = std::max(longest, glm::length(mesh.positions[a] - mesh.positions[b]));
    }
  }
  return longest;
}

std::vector<std::string> duplicate_vertices(const PatchMesh& mesh, double tolerance) {
  std::vector<std::string> problems;
  std::map<int, std::vector<int>> by_surface;
  for (const Patch& p : mesh.patches) {
    for (int v : vertices_of(p)) by_surface[p.surface].push_back(v);
  }
  for (auto& [surface, vertices] : by_surface) {
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      for (std::size_t j = i + 1; j < vertices.size(); ++j) {
        if (glm::length(mesh.positions[static_cast<std::size_t>(vertices[i])] -
                        mesh.positions[static_cast<std::size_t>(vertices[j])]) <= tolerance) {
          problems.push_back("surface " + std::to_string(surface) + ": vertices " + std::to_string(vertices[i]) + " and " +
                             std::to_string(vertices[j]) + " coincide");
        }
      }
    }
  }
  return problems;
}

std::vector<std::string> t_junctions(const Scene& scene, const PatchMesh& mesh, double tolerance) {
  std::vector<std::string> problems;
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const int surface = static_cast<int>(s);
    // The surface's boundary: face edges that only one face uses.
    std::map<std::pair<int, int>, int> face_edges;
    for (const Face& f : scene.surfaces[s].faces) {
      for (std::size_t k = 0; k < f.vertices.size(); ++k) {
        const int a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
        ++face_edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    std::vector<std::pair<glm::dvec3, glm::dvec3>> boundary;
    for (const auto& [edge, count] : face_edges) {
      if (count == 1) {
        boundary.emplace_back(scene.positions[static_cast<std::size_t>(edge.first)],
                              scene.positions[static_cast<std::size_t>(edge.second)]);
      }
    }
    auto on_boundary = [&](const glm::dvec3& a, const glm::dvec3& b) {
      for (const auto& segment : boundary) {
        const glm::dvec3 p = segment.first, q = segment.second;
        auto near = [&](const glm::dvec3& x) {
          const glm::dvec3 pq = q - p;
          const double t = std::clamp(glm::dot(x - p, pq) / glm::dot(pq, pq), 0.0, 1.0);
          return glm::length(p + t * pq - x) <= tolerance;
        };
        if (near(a) && near(b)) return true;
      }
      return false;
    };

    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> uses;  // undirected → directed uses
    std::vector<int> surface_vertices;
    for (const Patch& p : mesh.patches) {
      if (p.surface != surface) continue;
      const auto v = vertices_of(p);
      for (std::size_t k = 0; k < v.size(); ++k) {
        const int a = v[k], b = v[(k + 1) % v.size()];
        uses[{std::min(a, b), std::max(a, b)}].emplace_back(a, b);
        surface_vertices.push_back(a);
      }
    }
    std::sort(surface_vertices.begin(), surface_vertices.end());
    surface_vertices.erase(std::unique(surface_vertices.begin(), surface_vertices.end()), surface_vertices.end());

    for (const auto& [edge, directed] : uses) {
      const glm::dvec3 a = mesh.positions[static_cast<std::size_t>(edge.first)];
      const glm::dvec3 b = mesh.positions[static_cast<std::size_t>(edge.second)];
      const std::string name = "surface " + std::to_string(surface) + " edge " + std::to_string(edge.first) + "-" +
                               std::to_string(edge.second);
      if (directed.size() > 2) problems.push_back(name + ": used by " + std::to_string(directed.size()) + " patches");
      if (directed.size() == 2 && directed[0] == directed[1]) problems.push_back(name + ": two patches run it the same way");
      if (directed.size() == 1 && !on_boundary(a, b)) problems.push_back(name + ": used once but not on the surface boundary");
      for (int w : surface_vertices) {
        if (w == edge.first || w == edge.second) continue;
        if (point_inside_segment(mesh.positions[static_cast<std::size_t>(w)], a, b, tolerance)) {
          problems.push_back(name + ": vertex " + std::to_string(w) + " lies inside it (a T-junction)");
        }
      }
    }
  }
  return problems;
}

std::vector<std::string> normals_off(const Scene& scene, const PatchMesh& mesh, double min_cosine) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
    const Patch& p = mesh.patches[i];
    const double c = glm::dot(p.normal, scene.surfaces[static_cast<std::size_t>(p.surface)].normal);
    if (c < min_cosine)
      problems.push_back("patch " + std::to_string(i) + " of surface " + std::to_string(p.surface) + ": cosine " +
                         std::to_string(c));
  }
  return problems;
}

void expect_well_formed(const Scene& scene, const PatchMesh& mesh) {
  const double tolerance = 1e-9 * scene.extent();
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    if (scene.materials[static_cast<std::size_t>(surface.material)].occluder_only()) continue;
    EXPECT_NEAR(patch_area(mesh, static_cast<int>(s)), surface.area, 1e-12 * surface.area)
        << "surface " << s << " '" << surface.name << "'";
  }
  const auto duplicates = duplicate_vertices(mesh, tolerance);
  EXPECT_TRUE(duplicates.empty()) << join(duplicates);
  const auto junctions = t_junctions(scene, mesh, tolerance);
  EXPECT_TRUE(junctions.empty()) << join(junctions);
  // Each patch faces like the face it lies in: the surface's normal for a planar surface, within
  // the spread of its triangles' normals for a split non-planar one.
  std::vector<double> min_cosine(scene.surfaces.size(), 1.0);
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    for (const Face& f : scene.surfaces[s].faces) {
      std::vector<glm::dvec3> points;
      for (int v : f.vertices) points.push_back(scene.positions[static_cast<std::size_t>(v)]);
      const glm::dvec3 n = glm::normalize(newell_normal(points));
      min_cosine[s] = std::min(min_cosine[s], glm::dot(n, scene.surfaces[s].normal));
    }
  }
  std::vector<std::string> off;
  for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
    const Patch& p = mesh.patches[i];
    const Surface& surface = scene.surfaces[static_cast<std::size_t>(p.surface)];
    const double c = glm::dot(p.normal, surface.normal);
    if (c < min_cosine[static_cast<std::size_t>(p.surface)] - 1e-9) {
      off.push_back("patch " + std::to_string(i) + " of '" + surface.name + "': cosine " + std::to_string(c));
    }
  }
  EXPECT_TRUE(off.empty()) << join(off);
}

}  // namespace radbake::scene::testing
