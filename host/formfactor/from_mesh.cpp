#include "formfactor/from_mesh.h"

#include <glm/geometric.hpp>

namespace radbake {
namespace {

// Newell's method: the normal and area of any simple polygon, planar or nearly so.
PatchPolygon polygon_of(std::vector<glm::dvec3> vertices) {
  glm::dvec3 twice_area_normal{0.0}, sum{0.0};
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    twice_area_normal += glm::cross(vertices[k], vertices[(k + 1) % vertices.size()]);
    sum += vertices[k];
  }
  const double length = glm::length(twice_area_normal);
  PatchPolygon p;
  p.area = 0.5 * length;
  p.normal = length > 0 ? twice_area_normal / length : glm::dvec3{0.0};
  p.centroid = sum / static_cast<double>(vertices.size());
  p.vertices = std::move(vertices);
  return p;
}

}  // namespace

FormFactorScene form_factor_scene(const scene::PatchMesh& mesh) {
  FormFactorScene s;
  s.patches.reserve(mesh.patches.size());
  for (const scene::Patch& patch : mesh.patches) {
    PatchPolygon p;
    for (int k = 0; k < patch.vertex_count; ++k)
      p.vertices.push_back(mesh.positions[static_cast<std::size_t>(patch.vertices[k])]);
    // The mesher's own area, centroid and normal: one definition of each patch.
    p.normal = patch.normal;
    p.centroid = patch.centroid;
    p.area = patch.area;
    s.patches.push_back(std::move(p));
  }
  for (const scene::OccluderFace& face : mesh.occluder_faces) {
    std::vector<glm::dvec3> v;
    for (int index : face.vertices) v.push_back(mesh.positions[static_cast<std::size_t>(index)]);
    s.occluders.push_back(polygon_of(std::move(v)));
  }
  return s;
}

}  // namespace radbake
