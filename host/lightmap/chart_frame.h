// The plane a surface's chart is drawn in: an orthonormal in-plane basis (u, v) with u × v along
// the surface's normal, so the chart shows the surface as seen from its front.
//
// Stable: the basis depends only on the surface's geometry. It starts with v along the world's
// up (+y) projected into the plane (−z for a surface within 8° of horizontal), then turns about the
// normal to the direction of one of the surface's patch edges that gives the smallest bounding
// rectangle (smallest turn on ties, to 1e-9 rad): a rotated block's top gets a tight square chart
// rather than the bounding box of a diamond.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/mesher.h"

namespace radbake::lightmap {

struct ChartFrame {
  glm::dvec3 normal{0.0};  // unit: the area-weighted mean of the surface's patch normals
  glm::dvec3 u{0.0};       // unit, in plane
  glm::dvec3 v{0.0};       // unit, in plane, normal × u
  glm::dvec2 min{0.0};     // the surface's vertices' smallest (p·u, p·v), scene units
  glm::dvec2 max{0.0};     // and largest
};

// `patches` are indices into mesh.patches, all of one surface (at least one).
ChartFrame chart_frame(const scene::PatchMesh& mesh, const std::vector<int>& patches);

}  // namespace radbake::lightmap
