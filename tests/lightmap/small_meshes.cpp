#include "small_meshes.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace radbake::lightmap::testing {

namespace {

int next_surface(const scene::PatchMesh& mesh) {
  int next = 0;
  for (const scene::Patch& p : mesh.patches) next = std::max(next, p.surface + 1);
  return next;
}

void add_patch(scene::PatchMesh& mesh, int surface, std::initializer_list<int> vertices) {
  scene::Patch patch;
  patch.surface = surface;
  patch.vertex_count = static_cast<int>(vertices.size());
  std::copy(vertices.begin(), vertices.end(), patch.vertices.begin());
  // Area vector of a planar polygon: ½ Σ p_k × p_k+1.
  glm::dvec3 twice_area(0.0), sum(0.0);
  for (int k = 0; k < patch.vertex_count; ++k) {
    const glm::dvec3 a = mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])];
    const glm::dvec3 b =
        mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>((k + 1) % patch.vertex_count)])];
    twice_area += glm::cross(a, b);
    sum += a;
  }
  patch.area = 0.5 * glm::length(twice_area);
  patch.normal = glm::normalize(twice_area);
  patch.centroid = sum / static_cast<double>(patch.vertex_count);  // enough for these tests: not used by the atlas
  mesh.patches.push_back(patch);
}

int add_vertex(scene::PatchMesh& mesh, int surface, glm::dvec3 p) {
  mesh.positions.push_back(p);
  mesh.vertex_surface.push_back(surface);
  return static_cast<int>(mesh.positions.size()) - 1;
}

}  // namespace

int add_grid(scene::PatchMesh& mesh, int nx, int ny, glm::dvec3 corner, glm::dvec3 along, glm::dvec3 across, double taper) {
  const int surface = next_surface(mesh);
  const int first = static_cast<int>(mesh.positions.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double s = static_cast<double>(i) / nx, t = static_cast<double>(j) / ny;
      add_vertex(mesh, surface, corner + s * along + t * across + s * t * taper * along);
    }
  const auto at = [&](int i, int j) { return first + j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) add_patch(mesh, surface, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return surface;
}

int add_triangle(scene::PatchMesh& mesh, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const int surface = next_surface(mesh);
  const int ia = add_vertex(mesh, surface, a), ib = add_vertex(mesh, surface, b), ic = add_vertex(mesh, surface, c);
  add_patch(mesh, surface, {ia, ib, ic});
  return surface;
}

scene::PatchMesh mixed_mesh() {
  scene::PatchMesh mesh;
  mesh.patch_size = 1.0;
  mesh.grey = false;
  add_grid(mesh, 3, 2, {0, 0, 0}, {3, 0, 0}, {0, 2, 0});         // a wall facing +z
  add_grid(mesh, 2, 2, {5, 0, 1}, {0, 0, 2}, {1.5, 0, 0}, 0.5);  // tapered, facing +y
  add_grid(mesh, 2, 2, {0, 5, 3}, {glm::sqrt(2.0), glm::sqrt(2.0), 0},
           {-glm::sqrt(2.0), glm::sqrt(2.0), 0});                      // a 2 × 2 square turned 45° about z
  add_triangle(mesh, {10, 0, 0}, {12.5, 0.3, 0.2}, {10.4, 1.9, 1.0});  // oblique
  add_triangle(mesh, {-3, -3, -3}, {-3, -1, -3}, {-3, -3, -0.5});      // facing −x
  return mesh;
}

}  // namespace radbake::lightmap::testing
