// Faces into surfaces: coplanar faces of one material that share edges form one surface, and so
// do the triangles of one split polygon. On the way, within such a group:
// - a vertex of one face lying inside another face's edge is inserted into that edge, so the
//   surface has no T-junction (the mesher shares vertices only along whole edges);
// - faces whose winding opposes the group's (the group's largest face decides) are flipped.
// Internal to radbake_scene.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/planar_faces.h"
#include "scene/scene.h"

namespace radbake::scene {

std::vector<Surface> group_surfaces(std::vector<PlanarFace>& faces, const std::vector<glm::dvec3>& positions,
                                    const std::vector<std::pair<int, int>>& coplanar, double tolerance,
                                    const std::vector<Material>& materials, const std::string& file, Diagnostics& out);

}  // namespace radbake::scene
