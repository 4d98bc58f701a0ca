// Per-patch radiosity carried to the mesh's vertices, for Gouraud shading, lightmap texels and
// vertex colours (DESIGN.md §1, "Display").
//
// Surface by surface (vertices are never shared across surfaces, so creases and material changes
// stay sharp):
// - A boundary vertex lies on a boundary edge of its surface: an edge that only one of the surface's
//   patches uses. Every other vertex of the surface is interior.
// - An interior vertex takes the area-weighted average of the patches around it.
// - A boundary vertex v is extrapolated linearly from the inside. Let P be the patches around v,
//   B̄ = Σ A_p B_p / Σ A_p their area-weighted average, and c̄ = Σ A_p c_p / Σ A_p the matching mean
//   of their centroids (where B̄ is "located"). Let u be the interior vertex nearest to v among the
//   vertices of P (lowest index on ties). Along the line from u through c̄, radiosity is taken to vary
//   linearly, and v is read off at its projection onto that line:
//       t = (v − u)·(c̄ − u) / |c̄ − u|²,   B_v = B_u + t (B̄ − B_u),
//   then clamped at zero per channel. On a grid of equal rectangles u, c̄ and v are collinear with
//   t = 2, so B_v = 2 B̄ − B_u (Cohen and Wallace's rule), and a radiosity linear across the surface
//   comes back exactly at every vertex. On uneven grids it is an approximation, like the average.
// - A boundary vertex with no interior vertex among its patches' vertices, and every vertex of a
//   surface that has no interior vertex at all (a strip one patch wide), takes B̄.
// Vertices no patch uses (occluders' vertices) get zero.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesher.h"

namespace radbake::display {

// `patch_radiosity` holds one linear value per patch of `mesh`; the result one per mesh position.
// Throws std::invalid_argument when the sizes differ.
std::vector<glm::dvec3> vertex_radiosity(const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& patch_radiosity);

}  // namespace radbake::display
