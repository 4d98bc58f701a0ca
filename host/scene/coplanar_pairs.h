// Pairs of faces that lie in one plane (either facing) and whose bounding boxes touch: the only
// pairs that can overlap, share an edge inside a surface or make a T-junction. Sweep and prune
// along x keeps it near n log n for ordinary scenes. Internal to radbake_scene.
#pragma once

#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/planar_faces.h"

namespace radbake::scene {

// (i, j) with i < j, sorted; faces already dropped are left out.
std::vector<std::pair<int, int>> coplanar_pairs(const std::vector<PlanarFace>& faces, const std::vector<glm::dvec3>& positions,
                                                double tolerance);

}  // namespace radbake::scene
