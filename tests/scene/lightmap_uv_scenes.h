// Scenes for the lightmap-layout tests, built to look like files written elsewhere: a glTF whose
// primitives carry TEXCOORD_1 (an engine's lightmap layout), and a UV sphere as an OBJ.
#pragma once

#include <filesystem>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace radbake::scene::testing {

// A 2 × 2 m floor at y = 0 facing up (x, z in [0, 2]) and a 0.5 × 0.5 m lamp at y = 1.5 facing
// down over its middle (x, z in [0.75, 1.25]), two triangles and one primitive each. TEXCOORD_1:
// the floor's point (x, z) at floor_uv(x, z); the lamp as `lamp` says.
enum class LampUv {
  apart,         // u in [0.88, 0.98], v in [0.05, 0.15]: beside the floor's square
  missing,       // the lamp's primitive has no TEXCOORD_1
  out_of_range,  // one corner at u = 1.25
  on_the_floor,  // the lamp's UVs over the floor's middle: the two overlap
};
inline glm::dvec2 floor_uv(double x, double z) { return {0.05 + 0.4 * x, 0.05 + 0.4 * z}; }
std::filesystem::path write_uv_floor_gltf(const std::filesystem::path& dir, LampUv lamp = LampUv::apart);

// A UV sphere of `segments` × `rings` (2·segments triangles at the poles, quads between, each
// written as two triangles), radius `radius`, facing inwards (its inside is lit by a small lamp
// at the centre, written too, a downward-facing square), as OBJ text with its MTL beside it.
std::filesystem::path write_uv_sphere_obj(const std::filesystem::path& dir, int segments, int rings, double radius);
// The triangles write_uv_sphere_obj writes for the sphere (the lamp not counted).
inline int uv_sphere_triangles(int segments, int rings) { return 2 * segments * (rings - 1); }

}  // namespace radbake::scene::testing
