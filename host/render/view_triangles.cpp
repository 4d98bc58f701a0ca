#include "render/view_triangles.h"

#include <algorithm>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "scene/polygon.h"

namespace radbake::render {

std::vector<ViewTriangle> view_triangles(const scene::Scene& scene, const scene::PatchMesh& mesh) {
  std::vector<ViewTriangle> triangles;
  triangles.reserve(mesh.patches.size() * 2 + mesh.occluder_faces.size() * 2);
  for (const scene::Patch& p : mesh.patches) {
    triangles.push_back({{p.vertices[0], p.vertices[1], p.vertices[2]}, p.normal, p.surface, false});
    if (p.vertex_count == 4) triangles.push_back({{p.vertices[0], p.vertices[2], p.vertices[3]}, p.normal, p.surface, false});
  }
  for (const scene::OccluderFace& face : mesh.occluder_faces) {
    std::vector<glm::dvec3> points;
    for (int v : face.vertices) points.push_back(mesh.positions[static_cast<std::size_t>(v)]);
    const glm::dvec3 normal = glm::normalize(scene::newell_normal(points));
    const auto frame = scene::PlaneFrame::from(points.front(), normal);
    const auto corners = scene::triangulate(frame.project(points));
    if (corners.empty())
      throw std::invalid_argument("view: occluder face of surface '" +
                                  scene.surfaces[static_cast<std::size_t>(face.surface)].name + "' cannot be triangulated");
    for (const auto& c : corners)
      triangles.push_back({{face.vertices[static_cast<std::size_t>(c[0])], face.vertices[static_cast<std::size_t>(c[1])],
                            face.vertices[static_cast<std::size_t>(c[2])]},
                           normal,
                           face.surface,
                           true});
  }
  return triangles;
}

scene::Bounds view_bounds(const scene::PatchMesh& mesh) {
  if (mesh.positions.empty()) return {};
  scene::Bounds b{mesh.positions.front(), mesh.positions.front()};
  for (const glm::dvec3& p : mesh.positions) b.min = glm::min(b.min, p), b.max = glm::max(b.max, p);
  return b;
}

double view_extent(const scene::PatchMesh& mesh) {
  const scene::Bounds b = view_bounds(mesh);
  const glm::dvec3 d = b.max - b.min;
  const double size = std::max({d.x, d.y, d.z});
  return size > 0.0 ? size : 1.0;
}

}  // namespace radbake::render
