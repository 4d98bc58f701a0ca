// The lightmap layout a file brings: glTF's TEXCOORD_1 (the set engines bake lightmaps into) or,
// for OBJ, which has one set, its `vt` when the user names it the lightmap layout (--uv scene).
// Kept as a triangle soup in scene units beside the surfaces, not threaded through welding,
// planar merging and meshing (a merged polygon has no per-corner UV of its own): the lightmap
// code finds the triangle under each texel or vertex by position (lightmap/scene_uv_layout.h).
#pragma once

#include <array>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace radbake::scene {

struct LightmapUvTriangle {
  std::array<glm::dvec3, 3> positions{};  // scene units, as the faces' (transformed for glTF)
  std::array<glm::dvec2, 3> uv{};         // (0, 0) the image's top-left corner, v down (glTF's convention)
  std::string where;                      // as messages name the face ("triangle 3 of meshes[0]...")
};

}  // namespace radbake::scene
