// A conforming grid over a surface of convex planar quads. Each quad edge gets
// n = ceil(length / patch_size) pieces, the largest over its class: opposite edges of a quad are
// one class (the quad's grid needs the same count on both), which links whole strips of quads
// across the surface. Edge points are computed once per edge, so neighbours share them; interior
// points are bilinear, i.e. on the straight lines between matching points of opposite edges, so
// every cell of a planar convex quad is a planar convex quad. Internal to radbake_scene.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace radbake::scene {

struct QuadGrid {
  std::vector<glm::dvec3> positions;      // the input corners first, then the new points
  std::vector<std::array<int, 4>> quads;  // counter-clockwise like their quad
};

QuadGrid grid_quads(const std::vector<glm::dvec3>& corners, const std::vector<std::array<int, 4>>& quads, double patch_size);

// A patch edge may exceed the target size by this factor. Real walls are rarely exact: the
// measured Cornell floor's slanted side is 559.209 mm, and at 559.2 / 16 it should still cut 16
// ways, not 17 (and an exact multiple must not gain a piece from rounding).
inline constexpr double kPatchSizeSlack = 1.01;

// How many pieces an edge of `length` gets: at least 1, each at most patch_size × kPatchSizeSlack.
int pieces_for(double length, double patch_size);

}  // namespace radbake::scene
