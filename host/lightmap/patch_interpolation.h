// A point inside a patch drawn in a chart (2D, texel units): is it inside, and with which weights
// do the patch's vertex values combine there. Barycentric on a triangle; bilinear on a quad, the
// weights of the (s, t) that the quad's bilinear map takes to the point (vertex 0 at (0, 0), 1 at
// (1, 0), 2 at (1, 1), 3 at (0, 1): the mesher's counter-clockwise order).
#pragma once

#include <array>

#include <glm/vec2.hpp>

namespace radbake::lightmap {

struct PatchPolygon {
  std::array<glm::dvec2, 4> corners{};
  int count = 0;  // 3 or 4
};

// Inside or on the boundary, within `slack` texels of an edge (either winding). The polygon is
// convex, as every patch is.
bool contains(const PatchPolygon& polygon, glm::dvec2 point, double slack = 1e-9);

// Weights per corner, summing to 1 (the fourth is 0 on a triangle). For a point inside; outside,
// the extension of the same formulas.
std::array<double, 4> interpolation_weights(const PatchPolygon& polygon, glm::dvec2 point);

}  // namespace radbake::lightmap
