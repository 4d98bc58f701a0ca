#include "display/vertex_radiosity.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace radbake::display {

namespace {

using scene::Patch;
using scene::PatchMesh;

// The patches around each vertex, as offsets into one flat list (compressed rows).
struct VertexPatches {
  std::vector<int> start;  // positions.size() + 1
  std::vector<int> patches;

  explicit VertexPatches(const PatchMesh& mesh) : start(mesh.positions.size() + 1, 0) {
    for (const Patch& p : mesh.patches)
      for (int k = 0; k < p.vertex_count; ++k) ++start[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)]) + 1];
    for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
    patches.resize(static_cast<std::size_t>(start.back()));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
      const Patch& p = mesh.patches[i];
      for (int k = 0; k < p.vertex_count; ++k)
        patches[static_cast<std::size_t>(fill[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])]++)] =
            static_cast<int>(i);
    }
  }
  std::size_t begin(std::size_t v) const { return static_cast<std::size_t>(start[v]); }
  std::size_t end(std::size_t v) const { return static_cast<std::size_t>(start[v + 1]); }
};

// A vertex is on the boundary when one of its edges is used by a single patch. Vertices are never
// shared across surfaces, so an edge's patches are all of one surface.
std::vector<bool> boundary_vertices(const PatchMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edge_uses;
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  auto for_each_edge = [&mesh](auto&& f) {
    for (const Patch& p : mesh.patches)
      for (int k = 0; k < p.vertex_count; ++k)
        f(p.vertices[static_cast<std::size_t>(k)], p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)]);
  };
  for_each_edge([&](int a, int b) { ++edge_uses[key(a, b)]; });
  std::vector<bool> boundary(mesh.positions.size(), false);
  for_each_edge([&](int a, int b) {
    if (edge_uses[key(a, b)] == 1) boundary[static_cast<std::size_t>(a)] = boundary[static_cast<std::size_t>(b)] = true;
  });
  return boundary;
}

}  // namespace

std::vector<glm::dvec3> vertex_radiosity(const PatchMesh& mesh, const std::vector<glm::dvec3>& patch_radiosity) {
  if (patch_radiosity.size() != mesh.patches.size())
    throw std::invalid_argument("vertex radiosity: " + std::to_string(patch_radiosity.size()) + " patch values for a mesh of " +
                                std::to_string(mesh.patches.size()) + " patches");
  const VertexPatches around(mesh);
  const std::vector<bool> boundary = boundary_vertices(mesh);
  const std::size_t n = mesh.positions.size();

  // The area-weighted average of the patches around each vertex, and the matching centroid mean.
  std::vector<glm::dvec3> average(n, glm::dvec3(0.0));
  std::vector<glm::dvec3> centroid_mean(n, glm::dvec3(0.0));
  for (std::size_t v = 0; v < n; ++v) {
    double area = 0.0;
    for (std::size_t k = around.begin(v); k < around.end(v); ++k) {
      const Patch& p = mesh.patches[static_cast<std::size_t>(around.patches[k])];
      average[v] += p.area * patch_radiosity[static_cast<std::size_t>(around.patches[k])];
      centroid_mean[v] += p.area * p.centroid;
      area += p.area;
    }
    if (area > 0.0) average[v] /= area, centroid_mean[v] /= area;
  }

  std::vector<glm::dvec3> result(n, glm::dvec3(0.0));
  for (std::size_t v = 0; v < n; ++v) {
    if (!boundary[v]) {
      result[v] = average[v];
      continue;
    }
    // The nearest interior vertex among the vertices of the patches around v.
    const glm::dvec3& at = mesh.positions[v];
    int nearest = -1;
    double nearest_d2 = 0.0;
    for (std::size_t k = around.begin(v); k < around.end(v); ++k) {
      const Patch& p = mesh.patches[static_cast<std::size_t>(around.patches[k])];
      for (int j = 0; j < p.vertex_count; ++j) {
        const int u = p.vertices[static_cast<std::size_t>(j)];
        if (boundary[static_cast<std::size_t>(u)]) continue;
        const glm::dvec3 d = mesh.positions[static_cast<std::size_t>(u)] - at;
        const double d2 = glm::dot(d, d);
        if (nearest < 0 || d2 < nearest_d2 || (d2 == nearest_d2 && u < nearest)) nearest = u, nearest_d2 = d2;
      }
    }
    if (nearest < 0) {
      result[v] = average[v];
      continue;
    }
    const glm::dvec3& u_at = mesh.positions[static_cast<std::size_t>(nearest)];
    const glm::dvec3 axis = centroid_mean[v] - u_at;
    const double axis2 = glm::dot(axis, axis);
    // c̄ on top of u (no direction to extrapolate along): the average is all there is.
    if (axis2 <= 1e-12 * nearest_d2) {
      result[v] = average[v];
      continue;
    }
    const double t = glm::dot(at - u_at, axis) / axis2;
    const glm::dvec3& b_u = average[static_cast<std::size_t>(nearest)];
    result[v] = glm::max(b_u + t * (average[v] - b_u), glm::dvec3(0.0));
  }
  return result;
}

}  // namespace radbake::display
