// Patch meshes written by hand for the lightmap tests, so the atlas is tested apart from the
// mesher: planar quad grids (possibly sheared or tapered) and triangles, each its own surface.
#pragma once

#include <glm/vec3.hpp>

#include "scene/mesher.h"

namespace radbake::lightmap::testing {

// Appends an nx × ny grid of quads spanning corner, corner + along, corner + across (and the
// fourth corner + along + across + taper · along: taper ≠ 0 makes trapezoids), counter-clockwise
// seen from along × across. Returns the new surface's index.
int add_grid(scene::PatchMesh& mesh, int nx, int ny, glm::dvec3 corner, glm::dvec3 along, glm::dvec3 across, double taper = 0.0);

// Appends one triangle patch as its own surface.
int add_triangle(scene::PatchMesh& mesh, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c);

// A mesh of several surfaces of different shapes and orientations, patch size 1.
scene::PatchMesh mixed_mesh();

}  // namespace radbake::lightmap::testing
