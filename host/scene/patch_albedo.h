// A patch's texture albedo: the mean, over the patch's area, of the texels under it. The surface
// keeps the file's textured triangles with their texture coordinates (Surface::texture_triangles);
// the patch (convex, in the surface's plane) is clipped against each of them in the patch's plane,
// each piece carried into texture space by its triangle's affine map, and the texels it covers there
// integrated exactly (scene/texel_coverage.h). Area a triangle's map squeezes to nothing (every
// corner at one texture coordinate) reads the texel at its centre. Patch area under no textured
// triangle (faces without texture coordinates) reads 1: the material's factor alone.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radbake::scene {

// `points`: the patch's corners, counter-clockwise seen from `normal`'s side.
glm::dvec3 patch_albedo(const Texture& texture, const std::vector<TextureTriangle>& triangles,
                        const std::vector<glm::dvec3>& points, const glm::dvec3& normal);

}  // namespace radbake::scene
