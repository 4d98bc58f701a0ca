// Sampling a solve's result into an atlas's texels.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"
#include "lightmap/atlas.h"
#include "scene/mesher.h"

namespace radbake::lightmap {

enum class Shading {
  smooth,  // the value interpolated inside the patch under the texel centre from per-vertex values
  flat,    // the per-patch value
};

// What the caller has; each mode reads one of the two (the other may stay empty).
struct LightmapValues {
  std::vector<glm::dvec3> per_vertex;  // indexed like PatchMesh::positions (smooth)
  std::vector<glm::dvec3> per_patch;   // indexed like PatchMesh::patches (flat)
};

// An atlas.width × atlas.height image: each covered texel the value under its centre (smooth:
// bilinear on a quad, barycentric on a triangle), each other texel of a chart's cell the value of
// the covered texel it repeats (Atlas::texel_source), black elsewhere. The values the mode needs
// must be sized like the mesh (std::invalid_argument naming which).
// Throws std::invalid_argument naming what is missing when `values` lacks what `shading` reads
// (one per mesh vertex for smooth, one per patch for flat).
void check_values(const scene::PatchMesh& mesh, const LightmapValues& values, Shading shading);

// Edge dilation: each texel whose source (Atlas::texel_source's convention: the covered texel it
// repeats, itself when covered, -1 for none) is another takes that texel's value.
void copy_texel_sources(image::LinearImage& image, const std::vector<int>& texel_source);

image::LinearImage bake_lightmap(const Atlas& atlas, const scene::PatchMesh& mesh, const LightmapValues& values,
                                 Shading shading = Shading::smooth);

}  // namespace radbake::lightmap
