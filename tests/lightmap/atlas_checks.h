// Invariants of an atlas, checked from its UVs with code of their own (not the atlas's
// rasteriser), each returning what is wrong so that a failing test says where. Each looks at the
// patches the atlas (one page of AtlasPages) charts, and at charts (of one or more surfaces).
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "lightmap/atlas.h"
#include "scene/mesher.h"

namespace radbake::lightmap::testing {

// A patch's corners in texel coordinates (UV × atlas size).
std::vector<glm::dvec2> texel_corners(const Atlas& atlas, const scene::PatchMesh& mesh, int patch);
// Inside a convex polygon of either winding, `margin` texels inside (negative: that far outside allowed).
bool inside_convex(const std::vector<glm::dvec2>& polygon, glm::dvec2 point, double margin);

// Texel centres inside patches of two different charts; texels strictly inside a patch (1e-6)
// that the atlas gives another patch or none.
std::vector<std::string> overlaps(const Atlas& atlas, const scene::PatchMesh& mesh);
// Covered texels of different charts closer than `padding` empty texels (Chebyshev).
std::vector<std::string> gutter_violations(const Atlas& atlas, const scene::PatchMesh& mesh, int padding);
// Patches holding no texel centre.
std::vector<std::string> patches_without_texel(const Atlas& atlas, const scene::PatchMesh& mesh);
// UVs of charted vertices outside [0, 1].
std::vector<std::string> uvs_out_of_range(const Atlas& atlas, const scene::PatchMesh& mesh);
// Bilinear sampling at `per_patch` points spread over each patch (corners, edges, inside): any of
// the four texels read outside the atlas, or not taking a covered texel of the same chart.
std::vector<std::string> bilinear_leaks(const Atlas& atlas, const scene::PatchMesh& mesh, int per_patch = 25);

// The first few lines of a list of problems, for a failure message.
std::string first_lines(const std::vector<std::string>& problems);

}  // namespace radbake::lightmap::testing
