// The mesh as triangles to draw and to cast rays at: every patch (a quad split along its 0–2
// diagonal) and every occluder face (ear-clipped: occluder faces are uncut polygons, possibly
// non-convex). Indices point into PatchMesh::positions, so vertex values apply unchanged.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::render {

struct ViewTriangle {
  std::array<int, 3> vertices{};  // counter-clockwise seen from the front
  glm::dvec3 normal{0.0};         // unit, the front
  int surface = 0;                // into Scene::surfaces
  bool occluder = false;          // from an occluder face: no radiosity of its own
};

// Throws std::invalid_argument naming the surface when an occluder face cannot be triangulated.
std::vector<ViewTriangle> view_triangles(const scene::Scene& scene, const scene::PatchMesh& mesh);

// The box around everything drawn (patches and occluders: all of PatchMesh::positions), and its
// largest side (1 for an empty or single-point mesh): the yardstick of the view's tolerances.
scene::Bounds view_bounds(const scene::PatchMesh& mesh);
double view_extent(const scene::PatchMesh& mesh);

}  // namespace radbake::render
