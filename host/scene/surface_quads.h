// Whether a surface can be gridded as quads: every face a convex planar quad, or triangles that
// pair up into such quads across their longest edges (glTF and most exporters triangulate every
// quad; pairing recovers it). Internal to radbake_scene.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radbake::scene {

// Quads with scene vertex indices, counter-clockwise; empty if any face stays a triangle or is
// not a convex quad.
std::optional<std::vector<std::array<int, 4>>> surface_as_quads(const Surface& surface, const std::vector<glm::dvec3>& positions);

}  // namespace radbake::scene
