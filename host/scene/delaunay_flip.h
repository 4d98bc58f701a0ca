// Lawson's edge flips: a triangulation made Delaunay, which of the triangulations of its points
// maximises the smallest angle. Ear clipping fans a convex piece with collinear corners (a contact
// cut ends on its edge: scene/contact_lines.h) into long thin triangles, and longest-edge
// refinement (scene/triangle_refine.h) keeps only half the smallest angle it is given: unflipped,
// the Cornell floor had 162 patches thinner than a lightmap texel, flipped 40. Internal to
// radbake_scene.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>

namespace radbake::scene {

// `triangles` (counter-clockwise, indices into `points`) with every interior edge whose two
// triangles form a strictly convex quad flipped while the far corner lies inside the other's
// circumcircle (beyond relative rounding), but for edges `fixed(a, b)` names (contacts). A flip
// keeps the triangulation conforming; boundary edges never change; at most 64 passes.
std::vector<std::array<int, 3>> flip_to_delaunay(const std::vector<glm::dvec2>& points, std::vector<std::array<int, 3>> triangles,
                                                 const std::function<bool(int, int)>& fixed = {});

}  // namespace radbake::scene
